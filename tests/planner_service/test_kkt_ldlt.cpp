// Our linear solver under Ipopt (planner_service/kkt, docs/planner.md "The linear solver"):
// the LDL^T on interior-point KKT matrices against a dense eigen-decomposition, the Pardiso
// calling convention Ipopt loads it through, and whole plans against Debian's MUMPS.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "duo/core/scenario.hpp"
#include "duo/planner/planner.hpp"
#include "kkt_ldlt.hpp"

extern "C" {
void pardisoinit(void* pt, const int* mtype, const int* solver, int* iparm, double* dparm,
                 int* error);
void pardiso(void** pt, const int* maxfct, const int* mnum, const int* mtype, const int* phase,
             const int* n, const double* a, const int* ia, const int* ja, const int* perm,
             const int* nrhs, int* iparm, const int* msglvl, double* b, double* x, int* error,
             double* dparm);
}

namespace duo::planner::internal {
namespace {

// Ipopt's augmented system for inequality rows only, in its order (x, s, y):
// [H 0 J^T; 0 S -I; J -I 0], H = W + Sigma_x banded, S = Sigma_s > 0, y's diagonal zero.
Eigen::MatrixXd kkt_matrix(int nx, int m, double hessian_shift, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> log_sigma(-8.0, 8.0);  // active and inactive rows
  const int n = nx + 2 * m;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < nx; ++i) {
    K(i, i) = 4.0 + hessian_shift;
    for (int j = i + 1; j < std::min(nx, i + 6); ++j) K(i, j) = K(j, i) = 0.5 * normal(rng);
  }
  for (int r = 0; r < m; ++r) {
    const int s = nx + r, y = nx + m + r;
    K(s, s) = std::pow(10.0, log_sigma(rng));
    K(s, y) = K(y, s) = -1.0;
    const int first = (r * nx) / m;  // each row couples a few neighbouring variables
    for (int c = first; c < std::min(nx, first + 5); ++c) K(y, c) = K(c, y) = normal(rng);
  }
  return K;
}

struct Csr {
  std::vector<int> row_begin{0}, columns;
  std::vector<double> values;
};

// One triangle of K as CSR (upper: Ipopt's layout for Pardiso), diagonal always stored.
Csr to_csr(const Eigen::MatrixXd& K, bool upper) {
  Csr c;
  const int n = static_cast<int>(K.rows());
  for (int r = 0; r < n; ++r) {
    for (int col = upper ? r : 0; col <= (upper ? n - 1 : r); ++col) {
      if (K(r, col) != 0.0 || r == col) {
        c.columns.push_back(col);
        c.values.push_back(K(r, col));
      }
    }
    c.row_begin.push_back(static_cast<int>(c.columns.size()));
  }
  return c;
}

int negative_eigenvalues(const Eigen::MatrixXd& K) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  return static_cast<int>((ev.array() < 0).count());
}

TEST(KktLdlt, InertiaAndSolutionOfInteriorPointKktMatrices) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int nx = 30 + trial, m = 40 + 2 * trial;
    const Eigen::MatrixXd K = kkt_matrix(nx, m, 0.0, rng);
    const Csr c = to_csr(K, trial % 2 == 0);
    KktLdlt ldlt;
    ldlt.analyze(nx + 2 * m, c.row_begin.data(), c.columns.data());
    const KktLdlt::Factorization f = ldlt.factor(c.values.data());
    ASSERT_TRUE(f.ok) << "trial " << trial;
    // Quasi-definite: as many negative eigenvalues as constraint rows.
    EXPECT_EQ(f.negative, m) << "trial " << trial;
    EXPECT_EQ(f.negative, negative_eigenvalues(K));
    EXPECT_EQ(f.positive, nx + m);
    Eigen::MatrixXd B = Eigen::MatrixXd::Random(K.rows(), 2);
    Eigen::MatrixXd X = B;
    ldlt.solve(X.data(), 2);
    // Backward error: the solution of a nearby system. The barrier terms span 1e-8..1e8,
    // so the forward error may be larger; Ipopt refines each solve against its residual.
    const double backward = (K * X - B).norm() / (K.norm() * X.norm() + B.norm());
    EXPECT_LT(backward, 1e-14) << "trial " << trial;
  }
}

TEST(KktLdlt, AnIndefiniteHessianShowsInTheInertia) {
  // Ipopt learns from the count that W needs its correction delta_w.
  std::mt19937 rng(3);
  const Eigen::MatrixXd K = kkt_matrix(20, 25, -7.0, rng);
  const Csr c = to_csr(K, true);
  KktLdlt ldlt;
  ldlt.analyze(static_cast<int>(K.rows()), c.row_begin.data(), c.columns.data());
  const KktLdlt::Factorization f = ldlt.factor(c.values.data());
  ASSERT_TRUE(f.ok);
  EXPECT_GT(f.negative, 25);
  EXPECT_EQ(f.negative, negative_eigenvalues(K));
}

TEST(KktLdlt, DuplicateEntriesAddUpAndTheValuesCanChange) {
  // [2 1; 1 -3] given as (0,0) 1.5 + 0.5, (0,1) 1, (1,1) -3, then new values on one pattern.
  const std::array<int, 3> row_begin{0, 3, 4};
  const std::array<int, 4> columns{0, 0, 1, 1};
  KktLdlt ldlt;
  ldlt.analyze(2, row_begin.data(), columns.data());
  const std::array<double, 4> first{1.5, 0.5, 1.0, -3.0};
  KktLdlt::Factorization f = ldlt.factor(first.data());
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.positive, 1);
  EXPECT_EQ(f.negative, 1);
  std::array<double, 2> b{3.0, -2.0};  // x = (1, 1)
  ldlt.solve(b.data(), 1);
  EXPECT_NEAR(b[0], 1.0, 1e-12);
  EXPECT_NEAR(b[1], 1.0, 1e-12);
  const std::array<double, 4> second{1.0, 1.0, 0.0, 5.0};  // diag(2, 5)
  f = ldlt.factor(second.data());
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.positive, 2);
}

TEST(KktLdlt, ASingularMatrixIsSaidToBe) {
  // The second row is empty: no pivot there, whatever the order.
  const std::array<int, 3> row_begin{0, 1, 1};
  const std::array<int, 1> columns{0};
  KktLdlt ldlt;
  ldlt.analyze(2, row_begin.data(), columns.data());
  const std::array<double, 1> values{2.0};
  EXPECT_FALSE(ldlt.factor(values.data()).ok);
}

TEST(KktLdlt, RefusesAColumnOutsideTheMatrix) {
  const std::array<int, 2> row_begin{0, 1};
  const std::array<int, 1> columns{3};
  KktLdlt ldlt;
  EXPECT_THROW(ldlt.analyze(1, row_begin.data(), columns.data()), std::invalid_argument);
}

// The calling sequence of Ipopt 3.11's PardisoSolverInterface, on a 1-based upper CSR.
TEST(PardisoAbi, ServesIpoptsCallingSequence) {
  std::mt19937 rng(11);
  const Eigen::MatrixXd K = kkt_matrix(12, 15, 0.0, rng);
  Csr c = to_csr(K, true);
  for (int& v : c.row_begin) ++v;
  for (int& v : c.columns) ++v;
  const int n = static_cast<int>(K.rows()), mtype = -2, solver = 0, one = 1, msglvl = 0;
  std::array<void*, 64> pt{};
  std::array<int, 64> iparm{};
  std::array<double, 64> dparm{};
  int error = 1, perm = 0;
  pardisoinit(pt.data(), &mtype, &solver, iparm.data(), dparm.data(), &error);
  ASSERT_EQ(error, 0);
  iparm[5] = 1;  // the solution overwrites B, as Ipopt asks
  double unused = 0.0;
  for (const int phase : {11, 22}) {
    const int none = 0;
    pardiso(pt.data(), &one, &one, &mtype, &phase, &n, c.values.data(), c.row_begin.data(),
            c.columns.data(), &perm, &none, iparm.data(), &msglvl, &unused, &unused, &error,
            dparm.data());
    ASSERT_EQ(error, 0) << "phase " << phase;
  }
  EXPECT_EQ(iparm[22], 15);  // IPARM(23): negative eigenvalues
  EXPECT_EQ(iparm[21], 12 + 15);
  EXPECT_EQ(iparm[13], 0);  // IPARM(14): no perturbed pivots
  Eigen::VectorXd b = Eigen::VectorXd::Random(n), rhs = b, x(n);
  const int phase = 33;
  pardiso(pt.data(), &one, &one, &mtype, &phase, &n, c.values.data(), c.row_begin.data(),
          c.columns.data(), &perm, &one, iparm.data(), &msglvl, b.data(), x.data(), &error,
          dparm.data());
  ASSERT_EQ(error, 0);
  EXPECT_LT((K * b - rhs).norm(), 1e-14 * (K.norm() * b.norm() + rhs.norm()));
  // A singular matrix: error -4, which Ipopt takes as "singular" and perturbs.
  std::vector<double> zero(c.values.size(), 0.0);
  const int factor = 22, none = 0;
  pardiso(pt.data(), &one, &one, &mtype, &factor, &n, zero.data(), c.row_begin.data(),
          c.columns.data(), &perm, &none, iparm.data(), &msglvl, &unused, &unused, &error,
          dparm.data());
  EXPECT_EQ(error, -4);
  const int release = -1;
  pardiso(pt.data(), &one, &one, &mtype, &release, &n, &unused, &perm, &perm, &perm, &none,
          iparm.data(), &msglvl, &unused, &unused, &error, dparm.data());
  EXPECT_EQ(error, 0);
  EXPECT_EQ(pt[0], nullptr);
}

TEST(PardisoAbi, RefusesWhatIpoptNeverAsks) {
  std::array<void*, 64> pt{};
  std::array<int, 64> iparm{};
  std::array<double, 64> dparm{};
  int error = 0;
  const int unsymmetric = 11, solver = 0;
  pardisoinit(pt.data(), &unsymmetric, &solver, iparm.data(), dparm.data(), &error);
  EXPECT_EQ(error, -1);
  const int mtype = -2, phase = 31, n = 1, one = 1;  // phase 3 before 1
  double v = 1.0;
  const std::array<int, 2> ia{1, 2};
  const std::array<int, 1> ja{1};
  pardiso(pt.data(), &one, &one, &mtype, &phase, &n, &v, ia.data(), ja.data(), nullptr, &one,
          iparm.data(), &one, &v, &v, &error, dparm.data());
  EXPECT_EQ(error, -1);
}

core::Scenario scenario(const std::string& name) {
  core::Scenario s =
      core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/" + name + ".yaml");
  core::validate_and_finish(s, name + ".yaml");
  return s;
}

// Through Ipopt: the same iterates to rounding, whichever solver factors the KKT systems.
// One half-step: unconverged half-steps amplify rounding, so longer runs drift apart
// (docs/planner.md, "Known limits"), and the comparison would test that drift.
TEST(LinearSolver, SolvesAsMumpsDoesOnOpen3) {
  core::Scenario s = scenario("open-3");
  s.planner.iterations = 1;
  PlanRequestOptions ours, mumps;
  mumps.linear_solver = LinearSolver::kMumps;
  const core::Plan a = plan(s, ours), b = plan(s, mumps);
  ASSERT_NE(a.status, core::PlanStatus::kError) << a.message;
  ASSERT_NE(b.status, core::PlanStatus::kError) << b.message;
  EXPECT_NEAR(a.cost.total, b.cost.total, 1e-6 * b.cost.total);
  EXPECT_EQ(a.optimizer.iterations(), b.optimizer.iterations());
  ASSERT_EQ(a.left.size(), b.left.size());
  for (std::size_t i = 0; i < a.left.size(); ++i) {
    EXPECT_NEAR(a.left[i].x, b.left[i].x, 1e-6) << i;
    EXPECT_NEAR(a.left[i].y, b.left[i].y, 1e-6) << i;
    EXPECT_NEAR(a.right[i].x, b.right[i].x, 1e-6) << i;
    EXPECT_NEAR(a.right[i].y, b.right[i].y, 1e-6) << i;
  }
}

TEST(LinearSolver, Names) {
  EXPECT_STREQ(to_string(LinearSolver::kLdlt), "ldlt");
  EXPECT_STREQ(to_string(LinearSolver::kMumps), "mumps");
}

}  // namespace
}  // namespace duo::planner::internal
