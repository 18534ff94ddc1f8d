#pragma once
// Where the computed eigenvalues of a Hamiltonian matrix or a symplectic/extended pencil fall
// against the stability boundary (imaginary axis or unit circle), with first-order
// perturbation radii for those near it, and whether that split is certified. Shared by the
// Hamiltonian, Cayley and QZ routes of the subspace step.
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "subspace.hpp"

namespace galata::riccati::detail {

// Eigenvalues this close to the boundary (relative) get a condition number and a perturbation
// radius; the others are classified by their sign alone.
inline constexpr double kCandidateBand = 1e-4;

// How the computed eigenvalues fall. A candidate near the boundary is certified on it when it
// lies within boundary_factor first-order perturbation radii of it and that radius is
// meaningful: finite and below the scale of the spectrum (||H||_F for a matrix, the pencil's
// ||L||/||M|| + |lambda| or 1 + |lambda| on the unit circle). A radius beyond that scale does
// not locate the eigenvalue at all, and nothing is certified.
struct Split {
  std::vector<int> stable;
  int stable_count = 0;
  int boundary_count = 0;   // certified on the boundary
  int uncertain_count = 0;  // near it, with a radius that is not meaningful
  double closest_distance = std::numeric_limits<double>::infinity();
  double closest_radius = 0.0;
  double uncertain_distance = std::numeric_limits<double>::infinity();
  double uncertain_radius = 0.0, uncertain_scale = 0.0;

  void Add(double distance, double radius, double scale, double boundary_factor) {
    if (!(radius < scale) || !std::isfinite(radius)) {
      ++uncertain_count;
      if (distance < uncertain_distance) {
        uncertain_distance = distance;
        uncertain_radius = radius;
        uncertain_scale = scale;
      }
      return;
    }
    if (distance <= boundary_factor * radius) ++boundary_count;
    if (distance < closest_distance) {
      closest_distance = distance;
      closest_radius = radius;
    }
  }
};

// False (with the status and message in out) unless the split is certified: no eigenvalue on
// the boundary, every radius meaningful, n stable eigenvalues. Only a certified boundary
// eigenvalue says that no stabilising solution exists.
bool CertifiedSplit(const Split& split, int n, bool discrete, const std::string& what,
                    SubspaceResult& out);

// One eigenvalue: its distance to the boundary and whether it is stable.
struct Classified {
  double distance;
  bool stable;
  bool finite;
};

Classified Classify(std::complex<double> lambda, bool finite, bool discrete);

}  // namespace galata::riccati::detail
