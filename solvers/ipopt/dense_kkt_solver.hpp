#pragma once
// A dense symmetric-indefinite solver (LAPACK's Bunch-Kaufman LDL', DSYTRF/DSYTRS) behind the
// MA27 calling convention, so that Ipopt can use it through its HSL loader (LSL_setMA27)
// instead of MUMPS. galata's programs have a few dozen variables and dense Jacobians: there a
// dense factorization is both the natural method and far cheaper than MUMPS, whose every call
// costs a fixed ~0.1 ms of bookkeeping (MUMPS 5.5 recomputes the size of its save structure
// on each call). Ipopt needs the inertia of the KKT matrix; it is read off the block-diagonal
// D (Sylvester's law). As MA27 with its default CNTL(3) = 0, only an exactly zero pivot counts
// as a zero eigenvalue; the matrix is then reported rank deficient (IFLAG = 3), which makes
// Ipopt regularise it. MA27's pivot threshold CNTL(1) has no counterpart and is ignored.
//
// The four functions have exactly MA27's argument lists (Ipopt's HSLLoader.h typedefs) and
// keep no state: the factor lives in A, the pivots in IW, as MA27's do.
namespace galata::ipopt_detail {

// Dense KKT factorizations beyond this order go to MUMPS (n^3/3 flops stops being small).
inline constexpr int kDenseKktMaxOrder = 400;

void DenseMa27Id(int* icntl, double* cntl);
void DenseMa27Ad(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep,
                 int* iw1, int* nsteps, int* iflag, int* icntl, double* cntl, int* info,
                 double* ops);
void DenseMa27Bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw,
                 int* liw, int* ikeep, int* nsteps, int* maxfrt, int* iw1, int* icntl,
                 double* cntl, int* info);
// The last argument is MA27's INFO (Ipopt's typedef names it CNTL); it is not written.
void DenseMa27Cd(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt,
                 double* rhs, int* iw1, int* nsteps, int* icntl, double* info);

// Installs the functions above as Ipopt's MA27 (once per process; thread-safe). The effect is
// process-wide: any Ipopt in the process that asks for linear_solver ma27 gets this solver
// (ADR 0009); Ipopt's default, MUMPS, is untouched.
void RegisterDenseKktSolverWithIpopt();

// Factorizations done so far in this process (DenseMa27Bd calls), for tests and diagnostics.
long long DenseKktFactorizations();

}  // namespace galata::ipopt_detail
