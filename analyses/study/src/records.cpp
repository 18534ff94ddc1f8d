// Record files (records.hpp): JSON Lines read back after a crash, merged across shards.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "galata/core/errors.hpp"
#include "galata/reporting/text.hpp"
#include "galata/study/records.hpp"

namespace galata::study {

namespace {

std::string Cell(const nlohmann::json* v) {
  if (v == nullptr || !v->is_number()) return "";
  std::ostringstream os;
  os.precision(17);
  os << v->get<double>();
  return os.str();
}

const nlohmann::json* At(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* key : path) {
    if (!p->is_object() || !p->contains(key)) return nullptr;
    p = &(*p)[key];
  }
  return p;
}

}  // namespace

RecordFile ReadRecordFile(const std::string& path, bool repair) {
  RecordFile out;
  const RecordScan scan = ScanRecordFile(path, repair, [&](const nlohmann::json& r, std::uint64_t, std::size_t) { out.records.push_back(r); });
  out.discarded_partial_line = scan.discarded_partial_line;
  return out;
}

std::vector<nlohmann::json> MergeRecords(std::vector<nlohmann::json> records, const std::string& where) {
  std::map<std::string, nlohmann::json> by_id;
  for (nlohmann::json& r : records) {
    const std::string id = r["point_id"].get<std::string>();
    auto [it, inserted] = by_id.emplace(id, r);
    if (!inserted && it->second != r)
      throw InputError(where, 0, id, "is recorded twice with different contents (two studies mixed, or a changed build?)");
  }
  std::vector<nlohmann::json> out;
  out.reserve(by_id.size());
  for (auto& [id, r] : by_id) out.push_back(std::move(r));
  return out;
}

std::vector<std::string> RecordFilesIn(const std::string& folder) {
  if (!std::filesystem::is_directory(folder)) throw InputError(folder, 0, "", "is not a folder of study records");
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.is_regular_file() && e.path().extension() == ".jsonl") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string RecordLine(const nlohmann::json& record) { return record.dump() + "\n"; }

std::optional<double> LeastDiskMarginAlpha(const nlohmann::json& loop) {
  std::optional<double> least;
  if (!loop.is_object() || !loop.contains("disk_margins") || !loop["disk_margins"].is_array()) return least;
  for (const nlohmann::json& d : loop["disk_margins"])
    if (d.is_object() && d.contains("alpha") && d["alpha"].is_number() && (!least || d["alpha"].get<double>() < *least))
      least = d["alpha"].get<double>();
  return least;
}

// The summary's columns beyond the fixed ones, from the records: the loops, the swept
// condition keys other than the four always written (mach, mass_kg, center_of_mass_aft_mac,
// load_factor, scale_<derivative>), and the simulation's metrics. A study's records share them;
// each list is taken from the first record that has any.
struct SummaryColumns {
  std::vector<std::string> loops, condition, metrics;
  void Learn(const nlohmann::json& record) {
    if (loops.empty())
      if (const nlohmann::json* l = At(record, {"analysis", "loops"}); l != nullptr && l->is_array())
        for (const nlohmann::json& loop : *l) loops.push_back(loop.value("name", ""));
    if (condition.empty())
      if (const nlohmann::json* c = At(record, {"condition"}); c != nullptr && c->is_object())
        for (const auto& [key, value] : c->items())
          if (key != "altitude_m" && key != "airspeed_m_s" && key != "flight_path_angle_rad" && key != "bank_rad") condition.push_back(key);
    if (metrics.empty())
      if (const nlohmann::json* m = At(record, {"simulation", "metrics"}); m != nullptr && m->is_object())
        for (const auto& [key, value] : m->items()) metrics.push_back(key);
  }
};

std::string SummaryHeader(const SummaryColumns& columns) {
  std::vector<std::string> header = {"point_id", "altitude_m", "airspeed_m_s", "flight_path_angle_rad", "bank_rad"};
  for (const std::string& c : columns.condition) header.push_back(c);
  for (const char* c : {"status", "alpha_rad", "theta_rad", "elevator_rad", "aileron_rad", "rudder_rad", "thrust_n"}) header.push_back(c);
  for (const std::string& l : columns.loops)
    for (const char* what : {"gain_margin", "phase_margin_deg", "disk_margin_alpha"}) header.push_back(l + "." + what);
  if (!columns.metrics.empty()) header.push_back("simulation.status");
  for (const std::string& m : columns.metrics) header.push_back("simulation." + m);
  return reporting::CsvRow(header);
}

std::string SummaryRow(const nlohmann::json& r, const SummaryColumns& columns) {
  std::vector<std::string> row = {r.value("point_id", ""),
                                  Cell(At(r, {"condition", "altitude_m"})),
                                  Cell(At(r, {"condition", "airspeed_m_s"})),
                                  Cell(At(r, {"condition", "flight_path_angle_rad"})),
                                  Cell(At(r, {"condition", "bank_rad"}))};
  for (const std::string& c : columns.condition) row.push_back(Cell(At(r, {"condition", c.c_str()})));
  row.push_back(r.value("status", ""));
  row.push_back(Cell(At(r, {"analysis", "trim", "alpha_rad"})));
  row.push_back(Cell(At(r, {"analysis", "trim", "theta_rad"})));
  for (const char* c : {"elevator_rad", "aileron_rad", "rudder_rad", "thrust_n"}) row.push_back(Cell(At(r, {"analysis", "trim", "controls", c})));
  const nlohmann::json* l = At(r, {"analysis", "loops"});
  for (std::size_t k = 0; k < columns.loops.size(); ++k) {
    const nlohmann::json* loop = l && l->is_array() && k < l->size() ? &(*l)[k] : nullptr;
    row.push_back(loop ? Cell(At(*loop, {"margins", "gain_margin"})) : "");
    row.push_back(loop ? Cell(At(*loop, {"margins", "phase_margin_deg"})) : "");
    const std::optional<double> least = loop ? LeastDiskMarginAlpha(*loop) : std::nullopt;
    const nlohmann::json value = least ? nlohmann::json(*least) : nlohmann::json();
    row.push_back(Cell(&value));
  }
  if (!columns.metrics.empty()) {
    const nlohmann::json* status = At(r, {"simulation", "status"});
    row.push_back(status != nullptr && status->is_string() ? status->get<std::string>() : "");
  }
  for (const std::string& m : columns.metrics) row.push_back(Cell(At(r, {"simulation", "metrics", m.c_str()})));
  return reporting::CsvRow(row);
}

RecordScan ScanRecordFile(const std::string& path, bool repair, const RecordVisitor& visit) {
  RecordScan out;
  if (!std::filesystem::exists(path)) return out;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot be read");
  std::string line;
  std::uint64_t offset = 0, kept = 0;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const bool terminated = !in.eof();
    nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    const bool whole = !record.is_discarded() && record.is_object() && record.contains("point_id") && record["point_id"].is_string();
    if (!terminated || !whole) {
      if (terminated && in.peek() != std::char_traits<char>::eof())
        throw InputError(path, number, "", "is not a study record (a JSON object with a string point_id)");
      out.discarded_partial_line = true;  // a line cut by a crash: the last one
      break;
    }
    visit(record, offset, line.size());
    ++out.records;
    offset += line.size() + 1;
    kept = offset;
  }
  in.close();
  if (repair && out.discarded_partial_line) std::filesystem::resize_file(path, kept);
  return out;
}

long WriteSorted(const std::vector<std::string>& files, const std::string& records_out, const std::string& summary_out) {
  struct Ref {
    std::string id;
    std::size_t file;
    std::uint64_t offset;
    std::size_t length;
  };
  std::vector<Ref> refs;
  SummaryColumns columns;
  for (std::size_t f = 0; f < files.size(); ++f)
    ScanRecordFile(files[f], false, [&](const nlohmann::json& r, std::uint64_t offset, std::size_t length) {
      refs.push_back({r["point_id"].get<std::string>(), f, offset, length});
      columns.Learn(r);
    });
  std::sort(refs.begin(), refs.end(), [](const Ref& a, const Ref& b) { return a.id < b.id; });
  std::vector<std::ifstream> in;
  for (const std::string& f : files) in.emplace_back(f, std::ios::binary);
  auto read = [&](const Ref& r) {
    std::string text(r.length, '\0');
    in[r.file].seekg(static_cast<std::streamoff>(r.offset));
    in[r.file].read(text.data(), static_cast<std::streamsize>(r.length));
    return text;
  };
  std::ofstream records, summary(summary_out, std::ios::binary);
  if (!records_out.empty()) records.open(records_out, std::ios::binary);
  summary << SummaryHeader(columns);
  long written = 0;
  std::string previous_id, previous_text;
  for (const Ref& r : refs) {
    const std::string text = read(r);
    if (r.id == previous_id) {
      if (nlohmann::json::parse(text) != nlohmann::json::parse(previous_text))
        throw InputError(files[r.file], 0, r.id, "is recorded twice with different contents (two studies mixed, or a changed build?)");
      continue;
    }
    if (!records_out.empty()) records << text << '\n';
    summary << SummaryRow(nlohmann::json::parse(text), columns);
    previous_id = r.id;
    previous_text = text;
    ++written;
  }
  if ((!records_out.empty() && !records) || !summary) throw std::runtime_error("cannot write the merged records or their summary");
  return written;
}

}  // namespace galata::study
