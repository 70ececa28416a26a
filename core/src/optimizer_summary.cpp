// The counts of a plan's optimiser report (plan.hpp), derived from its half-steps.
#include "duo/core/plan.hpp"

namespace duo::core {

int OptimizerSummary::converged() const {
  int n = 0;
  for (const HalfStepSummary& h : half_steps) n += h.converged ? 1 : 0;
  return n;
}

int OptimizerSummary::iterations() const {
  int n = 0;
  for (const HalfStepSummary& h : half_steps) n += h.iterations;
  return n;
}

}  // namespace duo::core
