#pragma once
// The buffer rule (docs/adr/0002-determinism.md): every array handed to LAPACK lives in a
// 64-byte-aligned buffer this library owns, workspace included. The ATLAS build of LAPACK picks
// kernels by the alignment of its arguments, and different kernels round differently: with
// Eigen's 16-byte-aligned heap storage the same input gave different Schur forms depending on
// where the allocator placed it. Copies are O(n^2) against the routines' O(n^3).
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include <Eigen/Core>
#include <lapacke.h>

namespace galata::lapack::detail {

inline lapack_int Int(Eigen::Index i) { return static_cast<lapack_int>(i); }

template <typename T>
class Aligned {
 public:
  explicit Aligned(std::size_t count) : count_(std::max<std::size_t>(count, 1)) {
    const std::size_t bytes = (count_ * sizeof(T) + 63) / 64 * 64;
    data_.reset(static_cast<T*>(std::aligned_alloc(64, bytes)));
    if (!data_) throw std::bad_alloc();
    std::memset(static_cast<void*>(data_.get()), 0, bytes);
  }
  T* get() { return data_.get(); }
  const T* get() const { return data_.get(); }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }
  std::size_t size() const { return count_; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::size_t count_;
  std::unique_ptr<T, Free> data_;
};

using Doubles = Aligned<double>;

inline Doubles Copy(const double* data, std::size_t count) {
  Doubles out(count);
  if (count > 0) std::memcpy(out.get(), data, sizeof(double) * count);
  return out;
}

inline Doubles Copy(const Eigen::MatrixXd& M) {
  return Copy(M.data(), static_cast<std::size_t>(M.size()));
}
inline Doubles Copy(const Eigen::VectorXd& v) {
  return Copy(v.data(), static_cast<std::size_t>(v.size()));
}

inline Eigen::MatrixXd ToMatrix(const Doubles& d, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M(rows, cols);
  if (M.size() > 0) std::memcpy(M.data(), d.get(), sizeof(double) * static_cast<std::size_t>(M.size()));
  return M;
}

inline Eigen::VectorXd ToVector(const Doubles& d, Eigen::Index n) {
  Eigen::VectorXd v(n);
  if (n > 0) std::memcpy(v.data(), d.get(), sizeof(double) * static_cast<std::size_t>(n));
  return v;
}

template <typename Derived>
void Store(const Doubles& d, Eigen::PlainObjectBase<Derived>& M) {
  if (M.size() > 0) std::memcpy(M.data(), d.get(), sizeof(double) * static_cast<std::size_t>(M.size()));
}

inline Aligned<lapack_logical> Logicals(const std::vector<int>& select) {
  Aligned<lapack_logical> out(select.size());
  for (std::size_t i = 0; i < select.size(); ++i) out[i] = select[i] ? 1 : 0;
  return out;
}

// The optimal workspace from a query (LWORK = -1) answer.
inline std::size_t Workspace(double query, std::size_t minimum) {
  return std::max<std::size_t>(static_cast<std::size_t>(query) + 1, minimum);
}

}  // namespace galata::lapack::detail
