#include "duo/controller/tracking_controller.hpp"

#include <cmath>

namespace duo::controller {

Saturated saturate(const Vec2& tau, double limit) {
  const double peak = tau.cwiseAbs().maxCoeff();
  if (!std::isfinite(peak)) return {Vec2::Zero(), true};  // never pass a NaN to the wheels
  if (peak <= limit) return {tau, false};
  return {tau * (limit / peak), true};
}

}  // namespace duo::controller
