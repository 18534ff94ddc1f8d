#pragma once
// A seeded family of large, badly conditioned CAREs of the kind reported in issue 17 (item 10):
// dense A with a few unstable modes that the inputs reach only weakly, so that ||X|| is large
// (about 2 lambda / epsilon^2 along the weak directions). Stabilisable and detectable by
// construction, in modal coordinates z = V'x with V orthogonal:
//   A = V blkdiag(A_s, diag(lambda_1..k)) V',  B = V B_z,  C = C_z V',  Q = C'C,  R = I,
// A_s a random dense stable block (spectral abscissa -0.5 by a shift), lambda_i > 0 distinct,
// the k rows of B_z belonging to the unstable modes scaled by epsilon (weakly controllable,
// never uncontrollable), the k columns of C_z belonging to them of norm about sqrt(p)
// (observable). The PBH margins of the unstable modes are therefore known in closed form:
// sigma_min([lambda_i I - A, B]) = ||row i of B_z|| (at most), ||C v_i|| = ||col i of C_z||.
// Not a collection example: there is no published solution, only these properties.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace galata::riccati {

struct WeaklyControllableOptions {
  int states = 150;
  int inputs = 5;
  int outputs = 5;
  int unstable_modes = 4;       // real, equally spaced in [0.2, 1.0]
  double weak_gain = 3e-6;      // epsilon: the scale of the unstable modes' rows of B_z
  std::uint32_t seed = 17;
};

struct WeaklyControllableCare {
  Eigen::MatrixXd A, B, Q, R, C;
  Eigen::MatrixXd V;                       // the orthogonal modal basis
  std::vector<double> unstable_eigenvalues;
  double stable_abscissa = 0.0;            // max Re of the eigenvalues of A_s (computed)
  // Construction facts (modal coordinates, exact up to the rounding of A = V A_z V'):
  std::vector<double> input_row_norms;     // ||row of B_z|| per unstable mode (PBH margin)
  std::vector<double> output_column_norms; // ||column of C_z|| per unstable mode
};

// Throws std::invalid_argument for sizes that do not fit (unstable_modes >= states, ...).
WeaklyControllableCare MakeWeaklyControllableCare(const WeaklyControllableOptions& options = {});

}  // namespace galata::riccati
