#pragma once
// Which LAPACK and BLAS the process is running on: the shared objects that hold dgeev_ and
// dgemm_, as the dynamic linker resolved them (Debian's alternatives, LD_LIBRARY_PATH or
// LD_PRELOAD decide), and the provider's name. Printed by `galata --version`; the generated
// benchmark pages and the determinism checks name it (ADR 0007).
#include <string>

namespace galata {

struct LinearAlgebraProvider {
  std::string lapack;            // e.g. /usr/lib/x86_64-linux-gnu/atlas/liblapack.so.3.10.3
  std::string blas;              // e.g. /usr/lib/x86_64-linux-gnu/libf77blas.so.3.10.3
  std::string lapack_interface;  // ILAVER: the LAPACK version the provider implements, e.g. "3.11.0"
  // "ATLAS 3.10.3", "reference LAPACK 3.11.0", "OpenBLAS 0.3.21 (serial)", or
  // "mixed: LAPACK <name>, BLAS <name>" when dgeev_ and dgemm_ come from different providers.
  std::string name;
};
LinearAlgebraProvider CurrentLinearAlgebraProvider();

}  // namespace galata
