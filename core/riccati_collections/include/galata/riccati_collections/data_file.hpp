#pragma once
// galata's Riccati data files (core/riccati_collections/data/*.dat): '#' comments, a first line
// 'format galata-riccati-data 1', then blocks
//   matrix NAME ROWS COLS         followed by ROWS lines of COLS numbers
//   sparse NAME ROWS COLS COUNT   followed by COUNT lines 'i j value' (1-based)
//   vector NAME LENGTH            followed by LENGTH lines of one number
// The files are compiled into the library, so the generators need no file system.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace galata::riccati {

struct DataFile {
  std::map<std::string, Eigen::MatrixXd> matrices;  // vectors are n x 1 matrices
  const Eigen::MatrixXd& Get(const std::string& name) const;  // throws std::out_of_range
};

// Throws galata::InputError ("file:line: key: problem") on any format error, an unknown
// keyword, a duplicate name, a bad number or a missing/extra row.
DataFile ParseDataFile(std::string_view text, const std::string& file_name);

// The compiled-in text of a data file ("carex_1_3.dat", ...); throws std::out_of_range.
std::string_view EmbeddedDataFile(const std::string& file_name);
std::vector<std::string> EmbeddedDataFileNames();

}  // namespace galata::riccati
