#pragma once
// A sparse LDL^T factorisation for the symmetric indefinite systems an interior-point
// method solves each iteration (Ipopt's augmented KKT matrix), with the inertia Ipopt needs
// to decide on its Hessian correction. It does not pivot: it orders the matrix once for
// low fill (AMD, from Eigen), which eliminates each slack before its constraint row and so
// leaves every pivot of a quasi-definite KKT matrix non-zero. A pivot that is zero or tiny
// anyway is reported as singular, which makes Ipopt perturb the matrix and try again, as it
// does for any solver without pivoting. The numbers are Eigen's SimplicialLDLT; the pattern
// handling and the inertia are ours.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

namespace duo::planner::internal {

class KktLdlt {
 public:
  //! The pattern, once per structure: `n` rows, `row_begin` (n + 1) and `columns` of a CSR
  //! matrix with 0-based indices that holds one triangle (either), diagonal included or not.
  void analyze(int n, const int* row_begin, const int* columns);

  struct Factorization {
    bool ok{false};  // false: singular, or a pivot too small to trust
    int positive{0};
    int negative{0};
  };
  //! The numbers, in the order of the pattern given to analyze().
  Factorization factor(const double* values);

  //! Solves for `count` right-hand sides stored one after the other, in place.
  void solve(double* rhs, int count) const;

  int size() const { return n_; }

 private:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  int n_{0};
  Matrix lower_;             // the matrix's lower triangle, column-major
  std::vector<int> target_;  // input entry k -> its slot in lower_'s values
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
};

}  // namespace duo::planner::internal
