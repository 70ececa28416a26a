#include "retime.hpp"

#include <algorithm>
#include <cmath>

namespace duo::planner::internal {

DuoProgress duo_progress(const DuoPath& fine, double turn_scale) {
  const std::size_t fine_points = fine.left.size();
  DuoProgress p;
  p.progress.assign(fine_points, 0.0);
  for (std::size_t k = 1; k < fine_points; ++k) {
    const double dl = (fine.left[k].head<2>() - fine.left[k - 1].head<2>()).norm();
    const double dr = (fine.right[k].head<2>() - fine.right[k - 1].head<2>()).norm();
    const double tl = std::abs(fine.left[k][2] - fine.left[k - 1][2]);
    const double tr = std::abs(fine.right[k][2] - fine.right[k - 1][2]);
    p.progress[k] = p.progress[k - 1] + std::max({dl, dr, tl * turn_scale, tr * turn_scale});
    p.turn += std::max(tl, tr);
  }
  return p;
}

std::vector<double> retime(const std::vector<double>& progress, int n,
                           const std::vector<std::size_t>& keep) {
  const std::size_t fine_points = progress.size();
  // Point i sits at progress i / (n - 1) of the total, interpolated between fine points: a
  // fine step that turns a robot more than a point may (a cusp) is spread over several.
  std::vector<double> picks(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double target = progress.back() * i / (n - 1);
    const auto it = std::lower_bound(progress.begin(), progress.end(), target);
    const std::size_t k = static_cast<std::size_t>(
        std::clamp<long>(it - progress.begin(), 1, static_cast<long>(fine_points) - 1));
    const double span = progress[k] - progress[k - 1];
    const double f = span > 0 ? std::clamp((target - progress[k - 1]) / span, 0.0, 1.0) : 1.0;
    picks[static_cast<std::size_t>(i)] = static_cast<double>(k - 1) + f;
  }
  picks.front() = 0.0;
  picks.back() = static_cast<double>(fine_points - 1);
  // A detour's tip is the one instant its chord spans its circle: the nearest point moves
  // onto it exactly (its neighbours' steps change by at most a fraction of a step).
  for (std::size_t tip : keep) {
    const auto nearest =
        std::min_element(picks.begin() + 1, picks.end() - 1, [&](double a, double b) {
          return std::abs(a - static_cast<double>(tip)) < std::abs(b - static_cast<double>(tip));
        });
    if (nearest != picks.end() - 1) *nearest = static_cast<double>(tip);
  }
  return picks;
}

}  // namespace duo::planner::internal
