// libFuzzer target: the system-file loader on arbitrary bytes.
#include <cmath>
#include <numbers>

#include "fuzz_support.hpp"
#include "galata/models/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return galata::fuzz::FuzzLoader(data, size, galata::LoadSystemText, [](const galata::StateSpace& s) {
    s.Validate();  // sizes and finiteness
    galata::fuzz::Require(s.num_states() > 0 && s.num_inputs() > 0 && s.num_outputs() > 0, "a system has states, inputs and outputs");
    if (s.is_discrete())
      galata::fuzz::Require(std::isfinite(std::numbers::pi / s.sample_time_s), "the Nyquist frequency pi/Ts is finite");
  });
}
