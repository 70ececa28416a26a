#pragma once
// Stage 4, the net-length estimate of Sec. IV-B for `net.length: auto`: a search over the
// scenario's net.search range for the length whose plan has the least total cost (Eq. 10)
// among feasible plans. A coarse sweep of evenly spaced lengths, then golden-section steps
// inside the bracket around the best feasible one. Lengths of one round run in parallel.

#include <functional>
#include <vector>

namespace duo::planner {

struct NetSearchOptions {
  int sweep_points{5};    // lengths of the coarse sweep, ends included
  int refine_steps{2};    // golden-section rounds after the sweep (two lengths each)
  void validate() const;  // throws std::invalid_argument naming the field
};

//! What one tried length gave.
struct NetTrial {
  double net_length{0.0};
  double total{0.0};  // total cost of its plan
  bool feasible{false};
  double infeasibility{0.0};  // how far from feasible its plan is (0 when feasible; planner.cpp)
  int lost{0};                // objects its net would not bring to the goal (sweep.hpp)
};

//! Evaluates lengths in [lo, hi]. `evaluate_batch` plans a batch of lengths (possibly in
//! parallel) and returns one trial each, in order. Returns every trial, in the order tried.
std::vector<NetTrial> search_net_length(
    double lo, double hi, const NetSearchOptions& options,
    const std::function<std::vector<NetTrial>(const std::vector<double>&)>& evaluate_batch);

//! The chosen trial: among feasible ones the one whose net loses the fewest objects, then of
//! least total; else the least infeasible (then fewest lost, then least total) overall. The
//! refinement steps go round this one too, so a range in which the sweep found nothing
//! feasible is searched near its most nearly feasible length.
int best_trial(const std::vector<NetTrial>& trials);

}  // namespace duo::planner
