#include "galata/robustness/linear_algebra_provider.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <memory>

namespace galata::robustness {

namespace {

// The symbols are looked up at run time, so that nothing here depends on how the libraries
// were linked: the first loaded object that defines them is the one every call reaches.
std::string ObjectOf(const char* name) {
  void* symbol = dlsym(RTLD_DEFAULT, name);
  if (symbol == nullptr) return "not loaded";
  Dl_info info{};
  if (dladdr(symbol, &info) == 0 || info.dli_fname == nullptr) return "unknown";
  const std::unique_ptr<char, decltype(&std::free)> real(realpath(info.dli_fname, nullptr), &std::free);
  return real ? std::string(real.get()) : std::string(info.dli_fname);
}

}  // namespace

LinearAlgebraProvider CurrentLinearAlgebraProvider() {
  return {ObjectOf("dgeev_"), ObjectOf("dgemm_")};
}

}  // namespace galata::robustness
