#pragma once
// The retiming of stage 2 (internal): where the plan's N points sit on the fine (1 cm) path
// of both robots. Points are placed by the duo's own progress, not by arc length, so the
// outer robot of a turn gets as many points as it travels and a robot turning on the spot
// as many as it turns (docs/planner.md, "Retiming").

#include <cstddef>
#include <vector>

#include "duo/planner/local_term.hpp"

namespace duo::planner::internal {

//! The duo's progress along its fine path: each fine step counts as the longest of the two
//! robots' steps and their turns (scaled to a length by `turn_scale` [m/rad]).
struct DuoProgress {
  std::vector<double> progress;  // cumulative, per fine point; 0 at the first
  double turn{0.0};              // summed over the steps, the larger robot turn of each [rad]
};
DuoProgress duo_progress(const DuoPath& fine, double turn_scale);

//! The n >= 2 points as fractional indices into the fine path: point i at progress
//! i / (n - 1) of the total, the ends exactly at the first and last fine points, and the
//! nearest interior point moved onto each of `keep` (fine indices: detour tips).
std::vector<double> retime(const std::vector<double>& progress, int n,
                           const std::vector<std::size_t>& keep);

}  // namespace duo::planner::internal
