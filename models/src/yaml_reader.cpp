#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

#include "yaml_document.hpp"

namespace galata::yaml {

int LineOf(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

YAML::Node LoadFile(const std::string& path) { return ParseDocument(ReadFileBytes(path), path); }

YAML::Node LoadText(const std::string& text, const std::string& display_name) {
  return ParseDocument(text, display_name);
}

namespace {

// A value from the file as a message shows it: at most 40 characters.
std::string Shorten(const std::string& s) { return s.size() > 40 ? s.substr(0, 40) + "..." : s; }
std::string Quote(const std::string& s) { return "\"" + Shorten(s) + "\""; }

std::string Sig(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

// Whether a decimal number that from_chars found out of range is too large (true) or too
// small (false): the decimal exponent of its first non-zero digit decides. `s` matched the
// from_chars grammar, so it is digits, at most one '.', and an optional exponent.
bool TooLarge(std::string_view s) {
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.remove_prefix(1);
  const std::size_t e = s.find_first_of("eE");
  const std::string_view mantissa = s.substr(0, e);
  long long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view digits = s.substr(e + 1);
    const bool negative = !digits.empty() && digits[0] == '-';
    if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) digits.remove_prefix(1);
    for (char c : digits) exponent = std::min(exponent * 10 + (c - '0'), 1'000'000'000LL);  // saturates
    if (negative) exponent = -exponent;
  }
  const std::size_t point = std::min(mantissa.find('.'), mantissa.size());
  const std::size_t first = mantissa.find_first_not_of("0.");
  if (first == std::string_view::npos) return false;
  const long long order = first < point ? static_cast<long long>(point - first) - 1
                                        : -static_cast<long long>(first - point);
  return order + exponent > 0;
}

}  // namespace

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) FailAt(node_, "", "must be a mapping of keys");
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) FailAt(kv.first, "", "keys must be plain names");
    const std::string k = kv.first.Scalar();
    if (key_lines_.count(k))
      FailAt(kv.first, k, "duplicate key (also at line " + std::to_string(key_lines_[k]) + ")");
    key_lines_[k] = LineOf(kv.first);
  }
}

std::string MapReader::KeyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void MapReader::Fail(const std::string& key, const std::string& problem) const {
  FailAt(node_, key, problem);
}

void MapReader::FailAt(const YAML::Node& node, const std::string& key,
                       const std::string& problem) const {
  // yaml-cpp places an empty value at the token after it (the next key); the key's line is
  // where the reader should look.
  const auto k = key_lines_.find(key);
  const int line = node.IsNull() && k != key_lines_.end() ? k->second : LineOf(node);
  ThrowInputError(file_, line, KeyPath(key), problem);
}

bool MapReader::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

std::vector<std::string> MapReader::Keys() const {
  std::vector<std::string> keys;
  for (const auto& kv : node_) keys.push_back(kv.first.Scalar());
  return keys;
}

YAML::Node MapReader::Get(const std::string& key) {
  YAML::Node n = node_[key];
  if (!n) Fail(key, "missing required key");
  consumed_.insert(key);
  return n;
}

double MapReader::ParseNumber(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) FailAt(n, key, "expected a number, found " + std::string(n.IsMap() ? "a mapping" : n.IsSequence() ? "a list" : "nothing"));
  if (n.Tag() == "!") FailAt(n, key, "expected a number, found the quoted string " + Quote(n.Scalar()));
  const std::string& s = n.Scalar();
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* special : {".nan", ".inf", "+.inf", "-.inf", "nan", "inf", "+inf", "-inf", "infinity", "-infinity"})
    if (lower == special) FailAt(n, key, "must be finite, found " + Quote(s));
  double v = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+' && (begin + 1 == end || begin[1] != '-')) ++begin;  // "+-1" stays refused
  const auto [ptr, ec] = std::from_chars(begin, end, v, std::chars_format::general);
  if (ptr != end || s.empty() || (ec != std::errc() && ec != std::errc::result_out_of_range))
    FailAt(n, key, "expected a number, found " + Quote(s));
  if (ec == std::errc::result_out_of_range)
    FailAt(n, key, TooLarge(s) ? "overflows double (largest " + Sig(std::numeric_limits<double>::max()) + "), found " + Quote(s)
                               : "underflows to zero in double (smallest normal " + Sig(std::numeric_limits<double>::min()) +
                                     "), found " + Quote(s));
  if (!std::isfinite(v)) FailAt(n, key, "must be finite, found " + Quote(s));
  // Subnormal numbers are refused: no physical quantity or coefficient in these files is
  // below 2.2e-308 in magnitude, and a value that small is a typo or an overflow waiting to
  // happen (pi / 1e-308, the Nyquist frequency of such a sample time, is infinite).
  if (v != 0.0 && std::abs(v) < std::numeric_limits<double>::min())
    FailAt(n, key, "is subnormal in double (below the smallest normal " + Sig(std::numeric_limits<double>::min()) +
                       "), found " + Quote(s));
  return v;
}

double MapReader::Number(const std::string& key) { return ParseNumber(Get(key), key); }

std::optional<double> MapReader::OptionalNumber(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  return Number(key);
}

double MapReader::PositiveNumber(const std::string& key) {
  const YAML::Node n = Get(key);
  const double v = ParseNumber(n, key);
  if (!(v > 0.0)) FailAt(n, key, "must be positive, found " + Shorten(n.Scalar()));
  return v;
}

std::string MapReader::String(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsScalar()) FailAt(n, key, "expected a text value");
  return n.Scalar();
}

std::optional<std::string> MapReader::OptionalString(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  return String(key);
}

std::string MapReader::Choice(const std::string& key, const std::vector<std::string>& allowed) {
  const YAML::Node n = Get(key);
  const std::string v = n.IsScalar() ? n.Scalar() : std::string();
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  FailAt(n, key, "must be one of {" + list + "}, found " +
                     (n.IsScalar() ? Quote(v) : n.IsSequence() ? "a list" : n.IsMap() ? "a mapping" : "nothing"));
}

MapReader MapReader::Map(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsMap()) FailAt(n, key, "expected a mapping of keys");
  return MapReader(n, file_, KeyPath(key));
}

std::optional<MapReader> MapReader::OptionalMap(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  return Map(key);
}

Eigen::MatrixXd MapReader::Matrix(const std::string& key, int rows, int cols) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) FailAt(n, key, "expected a matrix as a list of rows, e.g. [[1, 0], [0, 1]]");
  const int r = static_cast<int>(n.size());
  if (r == 0) FailAt(n, key, "the matrix has no rows");
  int c = -1;
  for (int i = 0; i < r; ++i) {
    const YAML::Node row = n[i];
    // A bare list of numbers is a single row only when the caller asked for one row.
    if (!row.IsSequence()) FailAt(row, key, "row " + std::to_string(i + 1) + " is not a list");
    if (c < 0) c = static_cast<int>(row.size());
    if (static_cast<int>(row.size()) != c)
      FailAt(row, key, "row " + std::to_string(i + 1) + " has " + std::to_string(row.size()) +
                           " entries, row 1 has " + std::to_string(c));
  }
  if (rows >= 0 && r != rows)
    FailAt(n, key, "expected " + std::to_string(rows) + " rows, found " + std::to_string(r));
  if (cols >= 0 && c != cols)
    FailAt(n, key, "expected " + std::to_string(cols) + " columns, found " + std::to_string(c));
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j)
      m(i, j) = ParseNumber(n[i][j], key + "[" + std::to_string(i + 1) + "][" + std::to_string(j + 1) + "]");
  return m;
}

std::vector<std::string> MapReader::StringList(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) FailAt(n, key, "expected a list of names");
  std::vector<std::string> out;
  for (const auto& e : n) {
    if (!e.IsScalar()) FailAt(e, key, "every entry must be a name");
    out.push_back(e.Scalar());
  }
  return out;
}

Eigen::VectorXd MapReader::Vector(const std::string& key, int size) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) FailAt(n, key, "expected a list of " + std::to_string(size) + " numbers");
  if (static_cast<int>(n.size()) != size)
    FailAt(n, key, "expected " + std::to_string(size) + " numbers, found " + std::to_string(n.size()));
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v(i) = ParseNumber(n[i], key + "[" + std::to_string(i + 1) + "]");
  return v;
}

std::vector<MapReader> MapReader::MapList(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) FailAt(n, key, "expected a list of mappings");
  std::vector<MapReader> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i + 1) + "]";
    if (!n[i].IsMap()) FailAt(n[i], item, "expected a mapping of keys");
    out.emplace_back(n[i], file_, KeyPath(item));
  }
  return out;
}

bool MapReader::IsMapping(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n && n.IsMap();
}

bool MapReader::IsSequence(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n && n.IsSequence();
}

long MapReader::PositiveInteger(const std::string& key, long max) {
  const YAML::Node n = Get(key);
  const double v = ParseNumber(n, key);
  if (!(v >= 1.0 && v <= static_cast<double>(max)) || v != std::floor(v))
    FailAt(n, key, "expected a whole number within [1, " + std::to_string(max) + "], found " + Shorten(n.Scalar()));
  return static_cast<long>(v);
}

std::vector<Eigen::Triplet<double, int>> MapReader::Entries(const std::string& key, int rows, int cols) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) FailAt(n, key, "expected a list of [row, column, value] entries (1-based)");
  std::vector<Eigen::Triplet<double, int>> out;
  out.reserve(n.size());
  std::map<std::pair<int, int>, int> seen;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const YAML::Node e = n[k];
    const std::string item = key + "[" + std::to_string(k + 1) + "]";
    if (!e.IsSequence() || e.size() != 3) FailAt(e, item, "expected [row, column, value]");
    auto index = [&](int i, int limit, const char* what) {
      const double v = ParseNumber(e[i], item);
      if (!(v >= 1.0 && v <= limit) || v != std::floor(v))
        FailAt(e, item, std::string(what) + " must be a whole number within [1, " + std::to_string(limit) + "], found " +
                            Shorten(e[i].Scalar()));
      return static_cast<int>(v) - 1;
    };
    const int r = index(0, rows, "the row"), c = index(1, cols, "the column");
    const double v = ParseNumber(e[2], item);
    const auto [it, fresh] = seen.emplace(std::make_pair(r, c), LineOf(e));
    if (!fresh)
      FailAt(e, item, "the entry (" + std::to_string(r + 1) + ", " + std::to_string(c + 1) + ") is given twice (also at line " +
                          std::to_string(it->second) + ")");
    out.emplace_back(r, c, v);
  }
  return out;
}

void MapReader::Finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!consumed_.count(k)) FailAt(kv.first, k, "unknown key");
  }
}

}  // namespace galata::yaml
