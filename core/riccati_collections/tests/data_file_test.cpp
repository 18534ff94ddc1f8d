#include "galata/riccati_collections/data_file.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "galata/core/errors.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata::riccati {
namespace {

std::string ReadSourceFile(const std::string& relative) {
  std::ifstream in(galata::testing::SourcePath(relative), std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

TEST(RiccatiDataFile, EmbeddedFilesAreTheFilesInTheSourceTree) {
  const std::vector<std::string> names = EmbeddedDataFileNames();
  EXPECT_EQ(names.size(), 14u);
  for (const std::string& name : names) {
    const std::string on_disk = ReadSourceFile("core/riccati_collections/data/" + name);
    ASSERT_FALSE(on_disk.empty()) << name;
    EXPECT_EQ(std::string(EmbeddedDataFile(name)), on_disk) << name;
  }
}

TEST(RiccatiDataFile, EveryFileParsesAndCarriesTheSlicotLicenceAndSource) {
  for (const std::string& name : EmbeddedDataFileNames()) {
    const std::string_view text = EmbeddedDataFile(name);
    EXPECT_NO_THROW(ParseDataFile(text, name)) << name;
    EXPECT_NE(text.find("Copyright (c) 1996-2025, The SLICOT Team"), std::string_view::npos) << name;
    EXPECT_NE(text.find("Redistribution and use in source and binary forms"), std::string_view::npos)
        << name;
    EXPECT_NE(text.find("SLICOT Working Note 1999-1"), std::string_view::npos) << name;
    EXPECT_NE(text.find("Transcribed from the SLICOT benchmark data file BB0"), std::string_view::npos)
        << name;
  }
}

TEST(RiccatiDataFile, BlocksHaveTheSizesTheSlicotReadStatementsRead) {
  // The sizes of BB01AD's and BB02AD's list-directed READ statements (NDEF/MDEF/PDEF tables).
  struct Expect {
    const char* file;
    const char* block;
    int rows, cols;
  };
  const Expect expected[] = {
      {"carex_1_3.dat", "A", 4, 4},      {"carex_1_3.dat", "B", 4, 2},
      {"carex_1_3.dat", "Q", 4, 4},      {"carex_1_4.dat", "A", 8, 8},
      {"carex_1_4.dat", "Q", 8, 8},      {"carex_1_5.dat", "B", 9, 3},
      {"carex_1_6.dat", "A", 30, 30},    {"carex_1_6.dat", "C", 5, 30},
      {"carex_2_9_lqr.dat", "A", 55, 55}, {"carex_2_9_lqr.dat", "C_rows_1_to_6", 6, 45},
      {"carex_2_9_kalman.dat", "B", 55, 2}, {"carex_4_4.dat", "mu", 211, 1},
      {"carex_4_4.dat", "delta", 211, 1}, {"carex_4_4.dat", "gamma", 210, 1},
      {"carex_4_4.dat", "kappa", 210, 1}, {"darex_1_5.dat", "B", 4, 2},
      {"darex_1_7.dat", "B", 4, 4},      {"darex_1_8.dat", "A", 5, 5},
      {"darex_1_10.dat", "B", 9, 3},     {"darex_1_11.dat", "A", 11, 11},
      {"darex_1_13.dat", "A_plant", 20, 20}, {"darex_1_13.dat", "B_plant", 20, 6},
      {"darex_1_13.dat", "C_plant", 6, 20}, {"darex_1_13.dat", "r_diagonal", 6, 1},
  };
  for (const Expect& e : expected) {
    const DataFile d = ParseDataFile(EmbeddedDataFile(e.file), e.file);
    const Eigen::MatrixXd& M = d.Get(e.block);
    EXPECT_EQ(M.rows(), e.rows) << e.file << " " << e.block;
    EXPECT_EQ(M.cols(), e.cols) << e.file << " " << e.block;
  }
}

TEST(RiccatiDataFile, KalmanFilterFileHoldsTheTransposeOfTheRegulatorMatrix) {
  // BB01AD reads the second B-767 file with the loop indices swapped: the dual problem.
  const Eigen::MatrixXd lqr = ParseDataFile(EmbeddedDataFile("carex_2_9_lqr.dat"), "lqr").Get("A");
  const Eigen::MatrixXd kalman =
      ParseDataFile(EmbeddedDataFile("carex_2_9_kalman.dat"), "kalman").Get("A");
  EXPECT_TRUE(galata::testing::MatrixNear(kalman, lqr.transpose(), 0.0, 0.0));
}

void ExpectInputError(const std::string& text, const std::string& expected_location) {
  try {
    ParseDataFile(text, "bad.dat");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected_location), std::string::npos)
        << e.what() << " (expected " << expected_location << ")";
  }
}

TEST(RiccatiDataFile, FormatErrorsNameTheFileTheLineAndTheKey) {
  const std::string head = "# comment\nformat galata-riccati-data 1\n";
  ExpectInputError("matrix A 1 1\n1\n", "bad.dat:1: format:");
  ExpectInputError(head + "tensor A 1 1\n1\n", "bad.dat:3: tensor: unknown keyword");
  ExpectInputError(head + "matrix A 2 2\n1 2\n3\n", "bad.dat:5: matrix A: row 2 has 1 numbers");
  ExpectInputError(head + "matrix A 1 2\n1 x\n", "bad.dat:4: matrix A: 'x' is not a finite number");
  ExpectInputError(head + "matrix A 1 1\n1\nmatrix A 1 1\n2\n", "bad.dat:5: A: a block of this name");
  ExpectInputError(head + "sparse S 2 2 1\n3 1 1.0\n", "bad.dat:4: sparse S: entry (3, 1) outside");
  ExpectInputError(head + "vector v 3\n1\n2\n", "bad.dat:5: vector v: the file ends inside");
  ExpectInputError(head + "matrix A 1 1\n1e999\n", "'1e999' is not a finite number");
}

TEST(RiccatiDataFile, UnknownNamesAreRejected) {
  EXPECT_THROW(EmbeddedDataFile("BB01103.dat"), std::out_of_range);
  const DataFile d = ParseDataFile(EmbeddedDataFile("carex_1_3.dat"), "carex_1_3.dat");
  EXPECT_THROW(d.Get("W"), std::out_of_range);
}

}  // namespace
}  // namespace galata::riccati
