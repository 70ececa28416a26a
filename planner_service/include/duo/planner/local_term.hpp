#pragma once
// The currency of the optimiser: one cost or constraint term evaluated on a few consecutive
// points of one robot's path, with its exact gradient and Hessian. Every cost family and
// constraint family produces these; the Ipopt adapter only scatters them into sparse arrays.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "duo/planner/radial.hpp"

namespace duo::planner {

//! One robot's state at a trajectory point: x [m], y [m], phi [rad]. Inside the optimiser
//! phi is unwrapped (continuous along the path), so differences of phi are plain differences.
using State = Eigen::Vector3d;
//! One robot's trajectory, N states.
using RobotPath = std::vector<State>;

//! Both robots' trajectories, point i of each meant for the same instant.
struct DuoPath {
  RobotPath left;
  RobotPath right;
};

//! A scalar term of up to three points of one path. Derivatives are with respect to
//! (x, y, phi) of each listed point in order: entry 3*k + c is component c of point k.
struct LocalTerm {
  static constexpr int kMaxPoints = 3;
  int points{0};                        // how many entries of `index` are used
  std::array<int, kMaxPoints> index{};  // indices into the path
  double value{0.0};
  Eigen::Matrix<double, 9, 1> gradient{Eigen::Matrix<double, 9, 1>::Zero()};
  Eigen::Matrix<double, 9, 9> hessian{Eigen::Matrix<double, 9, 9>::Zero()};

  //! A term of `n` consecutive points starting at `first`.
  static LocalTerm consecutive(int first, int n) {
    LocalTerm t;
    t.points = n;
    for (int k = 0; k < n; ++k) t.index[k] = first + k;
    return t;
  }

  //! Sets this one-point term to f(|v|), v the point's position less a fixed point or another
  //! robot's (radial.hpp): value, gradient and Hessian in the point's x, y.
  void set_radial(const Eigen::Vector2d& v, const Scalar1& f) {
    Eigen::Vector2d g;
    Eigen::Matrix2d H;
    radial_derivatives(v, f, &g, &H);
    value = f.value;
    gradient.head<2>() = g;
    hessian.block<2, 2>(0, 0) = H;
  }
};

}  // namespace duo::planner
