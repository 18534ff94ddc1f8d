#include "galata/analyses/loops.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace galata {

const char* ToString(FeedbackSign sign) { return sign == FeedbackSign::kPositive ? "positive" : "negative"; }

UnknownChannel::UnknownChannel(bool is_input, std::string name, std::string choices)
    : std::invalid_argument(std::string(is_input ? "input" : "output") + " '" + name + "' is not one of: " + choices),
      is_input_(is_input),
      name_(std::move(name)),
      choices_(std::move(choices)) {}

namespace {

std::vector<int> Indices(const std::vector<std::string>& available, const std::vector<std::string>& wanted,
                         bool is_input) {
  std::vector<int> indices;
  if (wanted.empty()) {
    for (int i = 0; i < static_cast<int>(available.size()); ++i) indices.push_back(i);
    return indices;
  }
  for (const auto& n : wanted) {
    if (available.empty())
      throw std::invalid_argument(std::string("BuildLoop: the plant's ") + (is_input ? "inputs" : "outputs") +
                                  " have no names, so '" + n + "' cannot be found");
    const auto it = std::find(available.begin(), available.end(), n);
    if (it == available.end()) {
      std::string list;
      for (const auto& x : available) list += (list.empty() ? "" : ", ") + x;
      throw UnknownChannel(is_input, n, list);
    }
    indices.push_back(static_cast<int>(it - available.begin()));
  }
  return indices;
}

}  // namespace

StateSpace BuildLoop(const StateSpace& plant, const LoopSpec& spec) {
  plant.Validate();
  if (!std::isfinite(spec.gain)) throw std::invalid_argument("BuildLoop: the gain of loop '" + spec.name + "' is not finite");
  const std::vector<int> in = Indices(plant.inputs, spec.inputs, true);
  const std::vector<int> out = Indices(plant.outputs, spec.outputs, false);
  if (!spec.channel_gains.empty() && spec.channel_gains.size() != in.size())
    throw std::invalid_argument("BuildLoop: loop '" + spec.name + "' has " + std::to_string(in.size()) +
                                " inputs but " + std::to_string(spec.channel_gains.size()) + " channel gains");
  for (double g : spec.channel_gains)
    if (!std::isfinite(g))
      throw std::invalid_argument("BuildLoop: a channel gain of loop '" + spec.name + "' is not finite");
  const double k = spec.feedback == FeedbackSign::kPositive ? -spec.gain : spec.gain;
  StateSpace r = plant;
  r.B.resize(plant.num_states(), static_cast<int>(in.size()));
  r.C.resize(static_cast<int>(out.size()), plant.num_states());
  r.D.resize(static_cast<int>(out.size()), static_cast<int>(in.size()));
  r.inputs.clear();
  r.outputs.clear();
  for (std::size_t j = 0; j < in.size(); ++j) {
    r.B.col(static_cast<int>(j)) = plant.B.col(in[j]);
    if (!plant.inputs.empty()) r.inputs.push_back(plant.inputs[in[j]]);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    r.C.row(static_cast<int>(i)) = plant.C.row(out[i]);
    if (!plant.outputs.empty()) r.outputs.push_back(plant.outputs[out[i]]);
    for (std::size_t j = 0; j < in.size(); ++j)
      r.D(static_cast<int>(i), static_cast<int>(j)) = k * plant.D(out[i], in[j]);
  }
  r.B *= k;
  for (std::size_t j = 0; j < spec.channel_gains.size(); ++j) {
    r.B.col(static_cast<int>(j)) *= spec.channel_gains[j];
    r.D.col(static_cast<int>(j)) *= spec.channel_gains[j];
  }
  r.Validate();
  return r;
}

}  // namespace galata
