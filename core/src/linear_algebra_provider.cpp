#include "galata/core/linear_algebra_provider.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <memory>

namespace galata {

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

bool Contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// " 3.10.3" from ".../liblapack.so.3.10.3"; empty when the file name has no full version.
std::string VersionOfFile(const std::string& path) {
  const auto at = path.rfind(".so.");
  if (at == std::string::npos) return "";
  const std::string v = path.substr(at + 4);
  return v.find('.') == std::string::npos ? "" : " " + v;
}

// OpenBLAS names its version and threading itself: openblas_get_config() begins with
// "OpenBLAS 0.3.21 ", openblas_get_parallel() is 0 for the serial build.
std::string OpenBlasName() {
  std::string name = "OpenBLAS";
  if (const auto config = reinterpret_cast<char* (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_config"))) {
    const std::string c = config();
    if (c.rfind("OpenBLAS ", 0) == 0) name += " " + c.substr(9, c.find(' ', 9) - 9);
  }
  if (const auto parallel = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"))) {
    const int mode = parallel();
    name += mode == 0 ? " (serial)" : mode == 1 ? " (pthreads)" : mode == 2 ? " (OpenMP)" : "";
  }
  return name;
}

// The provider an object belongs to, by Debian's file layout; the path itself if unknown.
std::string ProviderOf(const std::string& path) {
  if (path == "not loaded" || path == "unknown") return path;
  if (Contains(path, "openblas")) return OpenBlasName();
  if (Contains(path, "/atlas/") || Contains(path, "libatlas") || Contains(path, "libf77blas") ||
      Contains(path, "liblapack_atlas"))
    return "ATLAS" + VersionOfFile(path);
  if (Contains(path, "/lapack/liblapack.so")) return "reference LAPACK" + VersionOfFile(path);
  if (Contains(path, "/blas/libblas.so")) return "reference BLAS" + VersionOfFile(path);
  return path;
}

}  // namespace

LinearAlgebraProvider CurrentLinearAlgebraProvider() {
  LinearAlgebraProvider p{ObjectOf("dgeev_"), ObjectOf("dgemm_"), "", ""};
  if (const auto ilaver = reinterpret_cast<void (*)(int*, int*, int*)>(dlsym(RTLD_DEFAULT, "ilaver_"))) {
    int major = 0, minor = 0, patch = 0;
    ilaver(&major, &minor, &patch);
    p.lapack_interface = std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
  }
  const std::string lapack = ProviderOf(p.lapack), blas = ProviderOf(p.blas);
  const bool reference_pair = lapack.rfind("reference LAPACK", 0) == 0 && blas == "reference BLAS" + lapack.substr(16);
  p.name = lapack == blas || reference_pair ? lapack : "mixed: LAPACK " + lapack + ", BLAS " + blas;
  return p;
}

}  // namespace galata
