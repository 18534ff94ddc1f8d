// libFuzzer target: the system-file loaders on arbitrary bytes: a text that starts like a Matrix
// Market file goes to its reader (and what it reads must write and read back exactly), any other
// to the dense loader and to the sparse one (whose matrix_market references name no file here).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "fuzz_support.hpp"
#include "galata/models/model_file.hpp"
#include "galata/models/sparse_system_file.hpp"

namespace {

int FuzzMatrixMarket(const std::uint8_t* data, std::size_t size) {
  auto read = [](const std::string& text, const std::string& name) { return galata::ReadMatrixMarketText(text, name, "A.matrix_market"); };
  return galata::fuzz::FuzzLoader(data, size, read, [&](const galata::SparseMatrixd& m) {
    const std::string text = galata::MatrixMarketText(m, "written back");
    galata::SparseMatrixd r;
    try {
      r = read(text, "fuzz-written.mtx");
    } catch (const std::exception& e) {
      galata::fuzz::Finding(std::string("the written Matrix Market file is refused: ") + e.what());
    }
    galata::fuzz::Require(r.rows() == m.rows() && r.cols() == m.cols() && r.nonZeros() == m.nonZeros() &&
                              (galata::SparseMatrixd(r - m)).norm() == 0.0,
                          "the written Matrix Market file reads back exactly");
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size >= 14 && std::memcmp(data, "%%MatrixMarket", 14) == 0) return FuzzMatrixMarket(data, size);
  galata::fuzz::FuzzLoader(
      data, size, [](const std::string& text, const std::string& name) { return galata::LoadSparseSystemText(text, name, "/nonexistent-galata-fuzz"); },
      [](const galata::SparseStateSpace& s) { s.Validate(); });
  const std::string comment(reinterpret_cast<const char*>(data), std::min<std::size_t>(size, 64));
  return galata::fuzz::FuzzLoader(data, size, galata::LoadSystemText, [&](const galata::StateSpace& s) {
    s.Validate();  // sizes and finiteness
    // A static gain (D alone) has no states; every system has inputs and outputs.
    galata::fuzz::Require(s.num_states() >= 0 && s.num_inputs() > 0 && s.num_outputs() > 0, "a system has inputs and outputs");
    if (s.num_states() == 0) galata::fuzz::Require(s.A.size() == 0 && s.B.rows() == 0 && s.C.cols() == 0, "a static gain is D alone");
    if (s.is_discrete())
      galata::fuzz::Require(std::isfinite(std::numbers::pi / s.sample_time_s), "the Nyquist frequency pi/Ts is finite");
    // What the writer writes, the loader reads back exactly, whatever the names and the comment
    // (here the input's first bytes, as a model's name reaches `galata modes --write-system`).
    const std::string text = galata::SystemFileText(s, comment);
    galata::StateSpace r;
    try {
      r = galata::LoadSystemText(text, "fuzz-written.yaml");
    } catch (const std::exception& e) {
      galata::fuzz::Finding(std::string("the written system file is refused: ") + e.what() + "\n" + text);
    }
    auto same = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {  // an empty matrix has no data pointer
      return a.rows() == b.rows() && a.cols() == b.cols() &&
             (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
    };
    galata::fuzz::Require(same(r.A, s.A) && same(r.B, s.B) && same(r.C, s.C) && same(r.D, s.D) &&
                              r.sample_time_s == s.sample_time_s && r.states == s.states && r.inputs == s.inputs &&
                              r.outputs == s.outputs,
                          "the written system file reads back bit for bit:\n" + text);
  });
}
