// The assembled half-step NLP (what Ipopt sees): objective gradient, constraint Jacobian and
// the Lagrangian Hessian against finite differences, on a real scenario's baseline.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/constraints.hpp"
#include "duo/planner/trajectory_optimizer.hpp"
#include "half_step_problem.hpp"

namespace duo::planner::internal {
namespace {

core::Scenario corridor() {
  return core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/corridor-6.yaml");
}

// Two straight rows of points through the doorway of corridor-6, slightly perturbed.
DuoPath through_doorway(int n) {
  DuoPath p;
  std::mt19937 rng{7};
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  for (int i = 0; i < n; ++i) {
    const double x = 0.5 + 5.0 * i / (n - 1);
    p.left.emplace_back(x + noise(rng), 1.8 + noise(rng), 0.05 * noise(rng));
    p.right.emplace_back(x + noise(rng), 1.2 + noise(rng), 0.05 * noise(rng));
  }
  return p;
}

struct Fixture : ::testing::Test {
  core::Scenario scenario = corridor();
  core::DistanceField field{scenario.grid};
  HalfStepSettings settings() const {
    HalfStepSettings s;
    s.field = &field;
    s.circles = scenario.circles;
    s.objects = scenario.objects;
    s.weights = scenario.planner.weights;
    s.smoothness = {110, 110, 1};
    s.distance = {300, 10, 1e-3};
    s.expansion = expansion_params(scenario, 1.6);
    s.active_distance = 10.0;  // every pair and sample active: all rows are exercised
    return s;
  }
};

TEST_F(Fixture, ObjectiveGradientMatchesFiniteDifferences) {
  const DuoPath p = through_doorway(40);
  const HalfStepSettings s = settings();
  HalfStepProblem problem(p.left, p.right, true, s,
                          assign_coverage(p.left, p.right, scenario.circles, 1.5));
  const int n = problem.num_variables();
  std::vector<double> x(n), g(n);
  problem.get_variables(x.data());
  problem.objective_gradient(g.data());
  // The objective holds K2 = 1e7 terms: allow for round-off of f / h in the difference.
  const double h = 1e-5;
  problem.set_variables(x.data());
  const double roundoff = 1e-15 * std::abs(problem.objective()) / h;
  for (int k = 0; k < n; ++k) {
    std::vector<double> xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    problem.set_variables(xp.data());
    const double fp = problem.objective();
    problem.set_variables(xm.data());
    const double fm = problem.objective();
    const double fd = (fp - fm) / (2 * h);
    EXPECT_NEAR(g[k], fd, 1e-3 * std::max(1.0, std::abs(fd)) + 10 * roundoff) << "variable " << k;
  }
}

// Constraint values are computed alone (a line search's trial points need no derivatives):
// the rows that read the distance field must give the very numbers of their full terms.
TEST_F(Fixture, ValuesAloneAreTheValuesOfTheFullTerms) {
  const DuoPath p = through_doorway(30);
  const HalfStepSettings s = settings();
  HalfStepProblem problem(p.left, p.right, true, s,
                          assign_coverage(p.left, p.right, scenario.circles, 1.5));
  std::vector<double> g(problem.num_constraints());
  problem.constraint_values(g.data());
  int clearance = 0, chord = 0;
  for (std::size_t r = 0; r < problem.rows().size(); ++r) {
    const HalfStepProblem::Row& row = problem.rows()[r];
    if (row.kind == HalfStepProblem::Kind::kClearance) {
      EXPECT_EQ(g[r], clearance_term(p.left, row.i, field).value) << "row " << r;
      ++clearance;
    } else if (row.kind == HalfStepProblem::Kind::kChord) {
      EXPECT_EQ(g[r], chord_clearance_term(p.left, p.right, row.i, row.tau, field).value)
          << "row " << r;
      ++chord;
    }
  }
  EXPECT_GT(clearance, 0);
  EXPECT_GT(chord, 0);
}

TEST_F(Fixture, JacobianAndHessianMatchFiniteDifferences) {
  const DuoPath p = through_doorway(30);
  HalfStepSettings s = settings();
  s.convexify_constraint_hessians = false;  // the exact Lagrangian Hessian
  for (bool left : {true, false}) {
    HalfStepProblem problem(left ? p.left : p.right, left ? p.right : p.left, left, s,
                            assign_coverage(p.left, p.right, scenario.circles, 1.5));
    const int n = problem.num_variables(), m = problem.num_constraints();
    ASSERT_GT(m, 0);
    std::vector<double> x(n);
    problem.get_variables(x.data());
    // Dense Jacobian from the sparse one.
    const int nnz = problem.jacobian_nonzeros();
    std::vector<int> jr(nnz), jc(nnz);
    std::vector<double> jv(nnz);
    problem.jacobian_structure(jr.data(), jc.data());
    problem.jacobian_values(jv.data());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
    for (int k = 0; k < nnz; ++k) J(jr[k], jc[k]) += jv[k];
    const double h = 1e-6;
    std::vector<double> gp(m), gm(m);
    Eigen::MatrixXd Jfd(m, n);
    for (int k = 0; k < n; ++k) {
      std::vector<double> xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      problem.set_variables(xp.data());
      problem.constraint_values(gp.data());
      problem.set_variables(xm.data());
      problem.constraint_values(gm.data());
      for (int r = 0; r < m; ++r) Jfd(r, k) = (gp[r] - gm[r]) / (2 * h);
    }
    problem.set_variables(x.data());
    EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-4) << (left ? "left" : "right");
    // Lagrangian Hessian with random multipliers, against differences of the gradient of
    // the Lagrangian (objective gradient + J^T lambda).
    std::mt19937 rng{11};
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> lambda(m);
    for (double& l : lambda) l = u(rng);
    const Eigen::Map<Eigen::VectorXd> lam(lambda.data(), m);
    auto lagrangian_gradient = [&](const std::vector<double>& at) {
      problem.set_variables(at.data());
      std::vector<double> g(n);
      problem.objective_gradient(g.data());
      std::vector<double> v(nnz);
      problem.jacobian_values(v.data());
      Eigen::VectorXd out = Eigen::Map<Eigen::VectorXd>(g.data(), n);
      for (int k = 0; k < nnz; ++k) out[jc[k]] += v[k] * lambda[jr[k]];
      return out;
    };
    const int hn = problem.hessian_nonzeros();
    std::vector<int> hr(hn), hc(hn);
    std::vector<double> hv(hn);
    problem.set_variables(x.data());
    problem.hessian_structure(hr.data(), hc.data());
    problem.hessian_values(1.0, lambda.data(), hv.data());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < hn; ++k) {
      ASSERT_GE(hr[k], hc[k]) << "lower triangle only";
      H(hr[k], hc[k]) += hv[k];
      if (hr[k] != hc[k]) H(hc[k], hr[k]) += hv[k];
    }
    Eigen::MatrixXd Hfd(n, n);
    for (int k = 0; k < n; ++k) {
      std::vector<double> xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      Hfd.col(k) = (lagrangian_gradient(xp) - lagrangian_gradient(xm)) / (2 * h);
    }
    problem.set_variables(x.data());
    const double scale = std::max(1.0, Hfd.cwiseAbs().maxCoeff());
    EXPECT_LT((H - Hfd).cwiseAbs().maxCoeff() / scale, 1e-4) << (left ? "left" : "right");
  }
}

// The Hessian Ipopt gets by default: the objective's exact, every constraint row's share
// lambda_r Hess g_r made positive semidefinite, so their sum is too.
Eigen::MatrixXd dense_hessian(const HalfStepProblem& problem, double obj_factor,
                              const std::vector<double>& lambda) {
  const int n = problem.num_variables(), hn = problem.hessian_nonzeros();
  std::vector<int> hr(hn), hc(hn);
  std::vector<double> hv(hn);
  problem.hessian_structure(hr.data(), hc.data());
  problem.hessian_values(obj_factor, lambda.data(), hv.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < hn; ++k) {
    H(hr[k], hc[k]) += hv[k];
    if (hr[k] != hc[k]) H(hc[k], hr[k]) += hv[k];
  }
  return H;
}

TEST_F(Fixture, ConvexifiedConstraintCurvatureIsPositiveSemidefiniteAndLeavesTheObjectiveExact) {
  const DuoPath p = through_doorway(30);
  HalfStepSettings exact = settings();
  exact.convexify_constraint_hessians = false;
  const HalfStepSettings convex = settings();
  const auto assignment = assign_coverage(p.left, p.right, scenario.circles, 1.5);
  const HalfStepProblem a(p.left, p.right, true, exact, assignment);
  const HalfStepProblem b(p.left, p.right, true, convex, assignment);
  const int m = b.num_constraints();
  std::mt19937 rng{5};
  std::uniform_real_distribution<double> u(-1e3, 1e3);  // multipliers of either sign
  std::vector<double> lambda(m), none(m, 0.0);
  for (double& l : lambda) l = u(rng);
  // The objective part is untouched.
  const Eigen::MatrixXd Ha = dense_hessian(a, 1.0, none), Hb = dense_hessian(b, 1.0, none);
  EXPECT_LT((Ha - Hb).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, Ha.cwiseAbs().maxCoeff()));
  // The rows' part has no negative curvature left, where the exact one has plenty.
  const Eigen::MatrixXd Ca = dense_hessian(a, 0.0, lambda), Cb = dense_hessian(b, 0.0, lambda);
  const double scale = std::max(1.0, Ca.cwiseAbs().maxCoeff());
  const Eigen::VectorXd ea = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ca).eigenvalues();
  const Eigen::VectorXd eb = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Cb).eigenvalues();
  EXPECT_LT(ea.minCoeff(), -1e-3 * scale);
  EXPECT_GT(eb.minCoeff(), -1e-9 * scale);
  // Rows whose share is convex already keep it: the squared step rows with lambda >= 0.
  std::vector<double> steps(m, 0.0);
  for (int r = 0; r < m; ++r) {
    if (b.rows()[static_cast<std::size_t>(r)].kind == HalfStepProblem::Kind::kStep)
      steps[static_cast<std::size_t>(r)] = std::abs(lambda[static_cast<std::size_t>(r)]);
  }
  const Eigen::MatrixXd Sa = dense_hessian(a, 0.0, steps), Sb = dense_hessian(b, 0.0, steps);
  EXPECT_LT((Sa - Sb).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, Sa.cwiseAbs().maxCoeff()));
}

}  // namespace
}  // namespace duo::planner::internal
