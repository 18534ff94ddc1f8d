#pragma once
// Strict reading of galata's YAML files. Every problem is reported as
// `file:line: key.path: what is wrong`: unknown keys, missing keys, duplicate keys, values of
// the wrong type, quoted numbers, NaN and infinities, numbers that overflow, underflow or are
// subnormal in double, and matrices of the wrong size.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <yaml-cpp/yaml.h>

#include "galata/core/errors.hpp"

namespace galata::yaml {

// Reads and parses the file (see yaml_document.hpp for what is refused before any key is read);
// a syntax error becomes an InputError at the offending line.
YAML::Node LoadFile(const std::string& path);
// The same for the text of a file; `display_name` stands for its path in messages.
YAML::Node LoadText(const std::string& text, const std::string& display_name);

class MapReader {
 public:
  // `node` must be a mapping; `path` is the dotted key path of the node ("" for the root).
  MapReader(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  // Every key of the mapping, in file order (for mappings whose keys are names from elsewhere).
  std::vector<std::string> Keys() const;
  double Number(const std::string& key);
  std::optional<double> OptionalNumber(const std::string& key);
  double PositiveNumber(const std::string& key);
  std::string String(const std::string& key);
  std::optional<std::string> OptionalString(const std::string& key);
  // One of `allowed`; the message lists them.
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed);
  MapReader Map(const std::string& key);
  std::optional<MapReader> OptionalMap(const std::string& key);
  // A matrix as a list of rows; every row the same length; `rows`/`cols` < 0: any.
  Eigen::MatrixXd Matrix(const std::string& key, int rows = -1, int cols = -1);
  std::vector<std::string> StringList(const std::string& key);
  // A flat list of exactly `size` numbers, e.g. [0, 0, -9.8].
  Eigen::VectorXd Vector(const std::string& key, int size);
  // True when the key is present and its value is a mapping.
  bool IsMapping(const std::string& key) const;
  // True when the key is present and its value is a list.
  bool IsSequence(const std::string& key) const;
  // A whole number within [1, max].
  long PositiveInteger(const std::string& key, long max);
  // A list of [row, column, value] triples with 1-based indices within rows x cols, each
  // position at most once.
  std::vector<Eigen::Triplet<double, int>> Entries(const std::string& key, int rows, int cols);
  // A list of mappings, each read by its own MapReader (key path "key[i]").
  std::vector<MapReader> MapList(const std::string& key);

  // Refuses every key that was not read. Call once all known keys have been consumed.
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;
  [[noreturn]] void FailAt(const YAML::Node& node, const std::string& key,
                           const std::string& problem) const;
  const std::string& file() const { return file_; }
  std::string KeyPath(const std::string& key) const;

 private:
  YAML::Node Get(const std::string& key);
  double ParseNumber(const YAML::Node& node, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> consumed_;
  std::map<std::string, int> key_lines_;  // line of each key of this mapping
};

int LineOf(const YAML::Node& node);  // 1-based, 0 if unknown

}  // namespace galata::yaml
