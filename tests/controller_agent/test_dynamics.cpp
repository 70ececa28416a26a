// Eqs. 12-17: the matrices, the nonholonomic basis, the reduced model and the Eq. 17 fix.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "duo/controller/dynamics.hpp"
#include "duo/controller/plant.hpp"

namespace duo::controller {
namespace {

struct Geometry {
  const char* name;
  RobotParams params;
};
const Geometry kGeometries[] = {{"turtlebot", RobotParams::table_one()},
                                {"paper", RobotParams::paper_geometry()}};

struct RandomState {
  Vec3 q;
  Vec2 v;
  Vec2 tau;
  Vec3 external;
};
RandomState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomState s;
  s.q = {2.0 * u(rng), 2.0 * u(rng), M_PI * u(rng)};
  s.v = {0.3 * u(rng), 2.0 * u(rng)};
  s.tau = {1.5 * u(rng), 1.5 * u(rng)};
  s.external = {u(rng), u(rng), 0.2 * u(rng)};
  return s;
}

TEST(ControllerDynamics, VelocityBasisSpansTheConstraintNullspace) {
  std::mt19937 rng{7};
  for (const auto& g : kGeometries) {
    for (int i = 0; i < 200; ++i) {
      const RandomState s = random_state(rng);
      const Eigen::Vector2d st_at =
          velocity_basis(g.params, s.q).transpose() * constraint_matrix(g.params, s.q).transpose();
      EXPECT_LT(st_at.norm(), 1e-14) << g.name;
      EXPECT_NEAR(constraint_matrix(g.params, s.q).dot(pose_rate(g.params, s.q, s.v)), 0.0, 1e-14);
    }
  }
}

TEST(ControllerDynamics, PaperGeometryReproducesEquations13And14) {
  const RobotParams p = RobotParams::paper_geometry(0.02);
  const double phi = 0.7, s = std::sin(phi), c = std::cos(phi), m = p.mass, d = 0.02;
  const Vec3 q{0.3, -0.2, phi};
  Mat3 m_expected;
  m_expected << m, 0, m * d * s, 0, m, -m * d * c, m * d * s, -m * d * c, p.inertia;
  EXPECT_TRUE(inertia_matrix(p, q).isApprox(m_expected, 1e-15));
  Mat32 s_expected;
  s_expected << c, -d * s, s, d * c, 0, 1;
  EXPECT_TRUE(velocity_basis(p, q).isApprox(s_expected, 1e-15));
  EXPECT_TRUE(constraint_matrix(p, q).isApprox(RowVec3(-s, c, -d), 1e-15));
  Mat32 b_expected;
  b_expected << c, c, s, s, p.half_track, -p.half_track;
  EXPECT_TRUE(input_matrix(p, q).isApprox(b_expected / p.wheel_radius, 1e-15));
  // C as printed except C(1,2), whose sign the Lagrangian fixes (next test).
  const Vec3 q_dot{0.1, 0.05, 0.8};
  const Mat3 cm = coriolis_matrix(p, q, q_dot);
  EXPECT_NEAR(cm(0, 2), m * d * 0.8 * c, 1e-15);
  EXPECT_NEAR(cm(1, 2), m * d * 0.8 * s, 1e-15);
}

TEST(ControllerDynamics, InertiaMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng{11};
  for (const auto& g : kGeometries) {
    for (int i = 0; i < 50; ++i) {
      const Mat3 m = inertia_matrix(g.params, random_state(rng).q);
      EXPECT_TRUE(m.isApprox(m.transpose()));
      EXPECT_GT(m.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0) << g.name;
    }
  }
}

// x^T (M' - 2C) x = 0 for all x is the passivity property a Lagrangian C must have.
TEST(ControllerDynamics, CoriolisMatrixIsLagrangianWhileThePrintedSignIsNot) {
  std::mt19937 rng{13};
  for (const auto& g : kGeometries) {
    for (int i = 0; i < 100; ++i) {
      const RandomState s = random_state(rng);
      const Vec3 q_dot = pose_rate(g.params, s.q, s.v);
      const double h = 1e-7;
      const Mat3 m_dot =
          (inertia_matrix(g.params, s.q + h * q_dot) - inertia_matrix(g.params, s.q - h * q_dot)) /
          (2 * h);
      const Mat3 n = m_dot - 2.0 * coriolis_matrix(g.params, s.q, q_dot);
      const Vec3 x = Vec3::Random();
      EXPECT_NEAR(x.dot(n * x), 0.0, 1e-7) << g.name;
      // The paper's printed C(1,2) = -m d phi' sin(phi): not skew once sin(phi) != 0.
      Mat3 printed = coriolis_matrix(g.params, s.q, q_dot);
      printed(1, 2) = -printed(1, 2);
      const Mat3 n_printed = m_dot - 2.0 * printed;
      if (std::abs(std::sin(s.q.z()) * s.v.y()) > 0.1) {
        EXPECT_GT((n_printed + n_printed.transpose()).norm(), 1e-4) << g.name;
      }
    }
  }
}

TEST(ControllerDynamics, SolvedConstraintForceMatchesThePaperInItsGeometry) {
  std::mt19937 rng{17};
  const RobotParams p = RobotParams::paper_geometry();
  for (int i = 0; i < 100; ++i) {
    const RandomState s = random_state(rng);
    const Vec3 q_dot = pose_rate(p, s.q, s.v);
    const FullAcceleration f = full_acceleration(p, s.q, q_dot, s.tau);
    EXPECT_NEAR(f.lambda, paper_constraint_force(p, s.q, q_dot), 1e-12);
  }
}

TEST(ControllerDynamics, FullAccelerationKeepsTheConstraint) {
  std::mt19937 rng{19};
  for (const auto& g : kGeometries) {
    for (int i = 0; i < 100; ++i) {
      const RandomState s = random_state(rng);
      const Vec3 q_dot = pose_rate(g.params, s.q, s.v);
      const Vec3 q_ddot = full_acceleration(g.params, s.q, q_dot, s.tau, s.external).q_ddot;
      const RowVec3 a_dot{-std::cos(s.q.z()) * s.v.y(), -std::sin(s.q.z()) * s.v.y(), 0};
      EXPECT_NEAR(constraint_matrix(g.params, s.q).dot(q_ddot) + a_dot.dot(q_dot), 0.0, 1e-12);
    }
  }
}

// Eq. 16: q'' = S' v + S v'. The reduced model must give the same q'' as the full one.
TEST(ControllerDynamics, ReducedModelReproducesTheFullModelsAccelerations) {
  std::mt19937 rng{23};
  for (const auto& g : kGeometries) {
    for (int i = 0; i < 500; ++i) {
      const RandomState s = random_state(rng);
      const Vec3 q_dot = pose_rate(g.params, s.q, s.v);
      const Vec3 full = full_acceleration(g.params, s.q, q_dot, s.tau, s.external).q_ddot;
      const Vec2 v_dot = reduced_acceleration(g.params, s.q, s.v, s.tau, s.external);
      const Vec3 reduced =
          velocity_basis_rate(g.params, s.q, s.v.y()) * s.v + velocity_basis(g.params, s.q) * v_dot;
      EXPECT_LT((full - reduced).norm(), 1e-10) << g.name << " state " << i;
    }
  }
}

// The paper prints Cbar = S M S' + S^T C S; S M S' is not even defined (3x2 times 3x3).
// Dropping the S^T M S' term (the nearest reading) breaks the reproduction above.
TEST(ControllerDynamics, Equation17NeedsTheTransposeTermOfTheCorrection) {
  const RobotParams p = RobotParams::table_one();
  const Vec3 q{0.1, 0.2, 0.4};
  const Vec2 v{0.2, 1.5}, tau{0.3, -0.1};
  const Mat32 s = velocity_basis(p, q);
  const Vec3 q_dot = s * v;
  const ReducedModel r = reduced_model(p, q, v);
  const Mat2 without = s.transpose() * coriolis_matrix(p, q, q_dot) * s;
  const Vec2 v_dot_wrong = r.M_bar.inverse() * (r.B_bar * tau - without * v);
  const Vec3 full = full_acceleration(p, q, q_dot, tau).q_ddot;
  const Vec3 wrong = velocity_basis_rate(p, q, v.y()) * v + s * v_dot_wrong;
  EXPECT_GT((full - wrong).norm(), 1e-3);
  // Closed forms: with P0 on the axle and the CoM e ahead, Cbar = m e omega [[0,-1],[1,0]] and
  // Mbar = diag(m, J); in the paper's geometry (CoM on the axle) Cbar vanishes.
  const double mew = p.mass * p.com_offset * v.y();
  Mat2 c_expected;
  c_expected << 0, -mew, mew, 0;
  EXPECT_TRUE(r.C_bar.isApprox(c_expected, 1e-12));
  EXPECT_TRUE(r.M_bar.isApprox(Eigen::Vector2d(p.mass, p.inertia).asDiagonal().toDenseMatrix()));
  const RobotParams pp = RobotParams::paper_geometry();
  const ReducedModel rp = reduced_model(pp, q, v);
  EXPECT_LT(rp.C_bar.norm(), 1e-15);
  EXPECT_NEAR(rp.M_bar(1, 1), pp.inertia - pp.mass * 0.02 * 0.02, 1e-15);
  Mat2 b_expected;
  b_expected << 1, 1, p.half_track, -p.half_track;
  EXPECT_TRUE(r.B_bar.isApprox(b_expected / p.wheel_radius, 1e-12));
}

TEST(ControllerDynamics, GeneralisedForceOfAForceAtABodyPoint) {
  // A force along +y at a point 1 m ahead of P0 (robot facing +x) turns it counter-clockwise.
  const Vec3 f = generalised_force({0, 0, 0}, {0.0, 2.0}, {1.0, 0.0});
  EXPECT_TRUE(f.isApprox(Vec3(0, 2, 2)));
  // Facing +y, a point ahead is at +y: a force along -x there gives a positive moment too.
  const Vec3 g = generalised_force({0, 0, M_PI / 2}, {-2.0, 0.0}, {1.0, 0.0});
  EXPECT_NEAR(g.z(), 2.0, 1e-12);
}

TEST(ControllerPlant, ConservesEnergyAndTheConstraintWithoutTorque) {
  for (const auto& g : kGeometries) {
    Plant plant(g.params, {0, 0, 0.3});
    // Spin it up with some torque, then let it coast.
    for (int i = 0; i < 300; ++i) plant.step({0.05, -0.02}, 1e-3);
    const auto energy = [&] {
      return 0.5 * plant.q_dot().dot(inertia_matrix(g.params, plant.q()) * plant.q_dot());
    };
    const double e0 = energy();
    ASSERT_GT(e0, 1e-4);
    for (int i = 0; i < 10000; ++i) plant.step(Vec2::Zero(), 1e-3);
    EXPECT_NEAR(energy(), e0, 1e-6 * e0) << g.name;
    EXPECT_NEAR(constraint_matrix(g.params, plant.q()).dot(plant.q_dot()), 0.0, 1e-12);
  }
}

TEST(ControllerPlant, EqualTorquesDriveStraightAhead) {
  Plant plant(RobotParams::table_one(), {0, 0, M_PI / 2});
  for (int i = 0; i < 1000; ++i) plant.step({0.01, 0.01}, 1e-3);
  EXPECT_GT(plant.q().y(), 0.0);
  EXPECT_NEAR(plant.q().x(), 0.0, 1e-9);
  EXPECT_NEAR(plant.q().z(), M_PI / 2, 1e-9);
  // nu' = (tau_r + tau_l) / (r m) with P0 on the axle and no rotation.
  const double a = 0.02 / (0.033 * 1.43);
  EXPECT_NEAR(plant.v().x(), a * 1.0, 1e-9);
}

TEST(ControllerPlant, MoreRightTorqueTurnsCounterClockwise) {
  Plant plant(RobotParams::table_one(), {0, 0, 0});
  for (int i = 0; i < 500; ++i) plant.step({0.02, -0.02}, 1e-3);
  EXPECT_GT(plant.v().y(), 0.0);
  EXPECT_GT(plant.q().z(), 0.0);
}

TEST(ControllerDynamics, RejectsBadParameters) {
  RobotParams p = RobotParams::table_one();
  p.mass = 0;
  EXPECT_THROW(p.validate(), duo::config::ConfigError);
  p = RobotParams::table_one();
  p.wheel_radius = -1;
  EXPECT_THROW(p.validate(), duo::config::ConfigError);
  p = RobotParams::table_one();
  p.inertia = NAN;
  EXPECT_THROW(p.validate(), duo::config::ConfigError);
  EXPECT_THROW(RobotParams{}.validate(), duo::config::ConfigError);  // all zeros: build one
}

TEST(ControllerDynamics, ModelComesFromTheRobotDescription) {
  const duo::RobotDescription d;
  const RobotParams p = RobotParams::table_one();
  EXPECT_EQ(p, robot_params(d));
  EXPECT_EQ(p.mass, d.mass);
  EXPECT_EQ(p.half_track, d.wheel_separation / 2);
  EXPECT_EQ(p.wheel_radius, d.wheel_radius);
  EXPECT_EQ(p.com_offset, d.com_offset);
  EXPECT_EQ(p.inertia, d.inertia);
  // P0 moved ahead of the axle: the CoM offset is from P0 and the inertia about P0, so the
  // inertia about the axle (Mbar(1,1) with v = 0) is the description's whatever the choice.
  const RobotParams moved = robot_params(d, 0.05);
  EXPECT_DOUBLE_EQ(moved.com_offset, d.com_offset - 0.05);
  const ReducedModel r = reduced_model(moved, Vec3::Zero(), Vec2::Zero());
  EXPECT_NEAR(r.M_bar(1, 1), d.inertia, 1e-12);
}

}  // namespace
}  // namespace duo::controller
