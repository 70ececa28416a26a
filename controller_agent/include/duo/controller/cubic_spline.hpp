#pragma once
// A C2 cubic spline through time-stamped samples, clamped to zero slope at both ends: a plan
// starts and ends at rest, so the reference velocity is zero there too.

#include <vector>

namespace duo::controller {

class CubicSpline {
 public:
  struct Sample {
    double value{0}, first{0}, second{0};  // y, y', y''
  };

  //! `t` strictly increasing, the same size as `y`, at least 2 knots.
  //! Throws std::invalid_argument naming the bad knot.
  CubicSpline(std::vector<double> t, std::vector<double> y);

  //! Outside [t_front, t_back] the spline holds its end value with zero derivatives.
  Sample at(double t) const;
  double front_time() const { return t_.front(); }
  double back_time() const { return t_.back(); }

 private:
  std::vector<double> t_, y_;
  std::vector<double> m_;  // second derivatives at the knots
};

}  // namespace duo::controller
