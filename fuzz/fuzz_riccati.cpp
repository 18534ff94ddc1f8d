// libFuzzer target: the Riccati-problem loader on arbitrary bytes.
#include <initializer_list>

#include "fuzz_support.hpp"
#include "galata/models/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return galata::fuzz::FuzzLoader(data, size, galata::LoadRiccatiProblemText, [](const galata::RiccatiProblemFile& p) {
    using galata::fuzz::Require;
    const auto n = p.A.rows(), m = p.B.cols();
    Require(n > 0 && p.A.cols() == n && p.B.rows() == n && m > 0, "A is square and B has a row per state");
    Require(p.Q.rows() == n && p.Q.cols() == n && p.R.rows() == m && p.R.cols() == m, "Q is n x n and R is m x m");
    Require(p.S.size() == 0 || (p.S.rows() == n && p.S.cols() == m), "S is absent or n x m");
    Require(p.E.size() == 0 || (p.E.rows() == n && p.E.cols() == n), "E is absent or n x n");
    for (const auto* x : {&p.A, &p.B, &p.Q, &p.R, &p.S, &p.E}) Require(x->allFinite(), "every entry is finite");
  });
}
