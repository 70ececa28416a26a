#include "duo/planner/net_length.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace duo::planner {
namespace {

constexpr double kGolden = 0.381966011250105;  // 2 - phi: the golden-section fraction

}  // namespace

void NetSearchOptions::validate() const {
  if (sweep_points < 2) throw std::invalid_argument("net search: sweep_points must be >= 2");
  if (refine_steps < 0) throw std::invalid_argument("net search: refine_steps must be >= 0");
}

int best_trial(const std::vector<NetTrial>& trials) {
  // Feasible trials first, then by how far from feasible, objects lost and total cost.
  const auto key = [](const NetTrial& t) {
    return std::tuple(!t.feasible, t.feasible ? 0.0 : t.infeasibility, t.lost, t.total);
  };
  int best = -1;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    if (best < 0 || key(trials[k]) < key(trials[static_cast<std::size_t>(best)]))
      best = static_cast<int>(k);
  }
  return best;
}

std::vector<NetTrial> search_net_length(
    double lo, double hi, const NetSearchOptions& options,
    const std::function<std::vector<NetTrial>(const std::vector<double>&)>& evaluate_batch) {
  options.validate();
  if (!(lo > 0) || !(hi > lo)) {
    throw std::invalid_argument("net search: need 0 < lo < hi, got [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  std::vector<NetTrial> trials;
  auto run = [&](const std::vector<double>& lengths) {
    const std::vector<NetTrial> got = evaluate_batch(lengths);
    if (got.size() != lengths.size())
      throw std::logic_error("net search: batch returned the wrong count");
    trials.insert(trials.end(), got.begin(), got.end());
  };
  std::vector<double> sweep;
  for (int k = 0; k < options.sweep_points; ++k) {
    sweep.push_back(lo + (hi - lo) * k / (options.sweep_points - 1));
  }
  run(sweep);
  // Golden-section steps on both sides of the best length at once (two lengths per round,
  // planned in parallel), each into the gap to the nearest length already tried. With
  // nothing feasible yet, the best is the least infeasible length.
  for (int step = 0; step < options.refine_steps; ++step) {
    const int b = best_trial(trials);
    if (b < 0) break;
    const double x = trials[b].net_length;
    double left = lo, right = hi;
    for (const NetTrial& t : trials) {
      if (t.net_length < x - 1e-9) left = std::max(left, t.net_length);
      if (t.net_length > x + 1e-9) right = std::min(right, t.net_length);
    }
    std::vector<double> next;
    if (x - left > 0.02) next.push_back(x - kGolden * (x - left));
    if (right - x > 0.02) next.push_back(x + kGolden * (right - x));
    if (next.empty()) break;
    run(next);
  }
  return trials;
}

}  // namespace duo::planner
