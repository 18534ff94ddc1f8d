#include "galata/analyses/aircraft_modes.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace galata {

namespace {

int IndexOf(const StateSpace& s, const std::string& name) {
  const auto it = std::find(s.states.begin(), s.states.end(), name);
  if (it == s.states.end())
    throw std::invalid_argument("aircraft modes: the subsystem has no state named '" + name + "'");
  return static_cast<int>(it - s.states.begin());
}

struct Label {
  std::string name;
  std::vector<int> states;
};

// Every assignment of distinct labels to modes (4-state systems have at most 4 modes and 3
// labels, so exhaustive search is exact and cheap); the best total score wins.
void Assign(std::vector<Mode>& modes, const std::vector<Label>& labels) {
  const int nm = static_cast<int>(modes.size());
  std::vector<std::vector<double>> score(nm, std::vector<double>(labels.size()));
  for (int k = 0; k < nm; ++k)
    for (std::size_t j = 0; j < labels.size(); ++j)
      for (int i : labels[j].states) score[k][j] += modes[k].participation(i);
  std::vector<int> best(nm, -1), current(nm, -1);
  double best_total = -1.0;
  std::vector<bool> used(labels.size(), false);
  // Each mode takes one label or none; each label at most once.
  std::function<void(int, double)> search = [&](int k, double total) {
    if (k == nm) {
      if (total > best_total) {
        best_total = total;
        best = current;
      }
      return;
    }
    for (std::size_t j = 0; j < labels.size(); ++j) {
      if (used[j]) continue;
      used[j] = true;
      current[k] = static_cast<int>(j);
      search(k + 1, total + score[k][j]);
      used[j] = false;
    }
    current[k] = -1;
    search(k + 1, total);
  };
  search(0, 0.0);
  for (int k = 0; k < nm; ++k) {
    if (best[k] < 0) continue;
    modes[k].label = labels[best[k]].name;
    modes[k].label_score = score[k][best[k]];
  }
}

}  // namespace

std::vector<Mode> LongitudinalModes(const StateSpace& s) {
  std::vector<Mode> modes = ModalAnalysis(s.A);
  const int u = IndexOf(s, "u_m_s"), w = IndexOf(s, "w_m_s"), q = IndexOf(s, "q_rad_s"),
            theta = IndexOf(s, "theta_rad");
  Assign(modes, {{"phugoid", {u, theta}}, {"short_period", {w, q}}});
  return modes;
}

std::vector<Mode> LateralModes(const StateSpace& s) {
  std::vector<Mode> modes = ModalAnalysis(s.A);
  const int v = IndexOf(s, "v_m_s"), p = IndexOf(s, "p_rad_s"), r = IndexOf(s, "r_rad_s"),
            phi = IndexOf(s, "phi_rad");
  Assign(modes, {{"dutch_roll", {v, r}}, {"roll_subsidence", {p}}, {"spiral", {phi}}});
  return modes;
}

const Mode* FindMode(const std::vector<Mode>& modes, const std::string& label) {
  for (const auto& m : modes)
    if (m.label == label) return &m;
  return nullptr;
}

}  // namespace galata
