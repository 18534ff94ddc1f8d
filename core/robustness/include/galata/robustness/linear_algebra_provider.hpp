#pragma once
// Which LAPACK and BLAS the process is running on: the shared objects that hold dgeev_ and
// dgemm_, as the dynamic linker resolved them (Debian's alternatives or LD_LIBRARY_PATH decide).
// Printed by `galata --version`; the determinism checks name it.
#include <string>

namespace galata::robustness {

struct LinearAlgebraProvider {
  std::string lapack;  // e.g. /usr/lib/x86_64-linux-gnu/atlas/liblapack.so.3.10.3
  std::string blas;
};
LinearAlgebraProvider CurrentLinearAlgebraProvider();

}  // namespace galata::robustness
