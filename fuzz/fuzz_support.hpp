#pragma once
// What every loader's fuzz target checks. Bad input must end in a galata::InputError that
// names the input (the display name) and prints on one line without control characters; anything else is
// a finding: another exception (uncaught: libFuzzer reports the abort), a plain std::invalid_argument (its
// message names no file), a crash, a sanitizer report, a hang, or a loaded value that breaks
// the loader's promises (checked by the target's `check`).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include "galata/core/errors.hpp"

namespace galata::fuzz {

inline constexpr const char* kDisplayName = "fuzz-input.yaml";

[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "galata fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline void Require(bool ok, const std::string& what) {
  if (!ok) Finding("a loaded value breaks a promise: " + what);
}

// The message, as the CLI prints it, names the input first and holds no control character
// (a key or value from the file must not reach a terminal as raw bytes).
inline void CheckMessage(const InputError& e) {
  const std::string m = e.what();
  if (e.file() != kDisplayName || m.rfind(std::string(kDisplayName) + ":", 0) != 0)
    Finding("an InputError that does not name the input first: " + m);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const auto c = static_cast<unsigned char>(m[i]);
    const auto next = i + 1 < m.size() ? static_cast<unsigned char>(m[i + 1]) : 0;
    if (c < 0x20 || c == 0x7F || (c == 0xC2 && next >= 0x80 && next <= 0x9F))
      Finding("a control character in the message: " + m);
  }
}

template <typename Load, typename Check>
int FuzzLoader(const std::uint8_t* data, std::size_t size, Load load, Check check) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<decltype(load(text, kDisplayName))> loaded;
  try {
    loaded.emplace(load(text, kDisplayName));
  } catch (const InputError& e) {
    CheckMessage(e);
  } catch (const std::invalid_argument& e) {
    Finding(std::string("a std::invalid_argument that is not an InputError (no file, no line): ") + e.what());
  }
  if (!loaded) return 0;
  try {
    check(*loaded);
  } catch (const std::exception& e) {
    Finding(std::string("a loaded value fails its own validation: ") + e.what());
  }
  return 0;
}

}  // namespace galata::fuzz
