// bench_plan [SCENARIO...]: plans each case and prints one table row per case: status, N, net
// length, total cost, time per stage, Ipopt iterations, how many half-steps converged and the
// process's peak RSS. Without arguments it
// runs the cases: lab-8 with N = 200 and a fixed net (1.45 m, the paper's), lab-8
// with `auto`, and paper-sim (auto). A program, not a test: speed is measured, not asserted.
// Environment, for investigating a case: DUO_BENCH_LOG=debug (the planner's log, with each
// half-step's Ipopt status and worst constraint), DUO_BENCH_OUT=DIR (write each plan's JSON
// there), DUO_BENCH_ITERATIONS=K (override N_total; 0 returns the baseline itself),
// DUO_BENCH_LINEAR_SOLVER=mumps (Debian's MUMPS under Ipopt instead of our ldlt).
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "duo/common/log.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/planner.hpp"

namespace {

struct Case {
  std::string label;
  std::string file;
  std::optional<double> net_length;  // override; nullopt keeps the scenario's
  bool force_auto{false};
  std::optional<int> N;
};

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports kB
}

}  // namespace

int main(int argc, char** argv) {
  duo::log::set_level(std::getenv("DUO_BENCH_LOG") ? std::getenv("DUO_BENCH_LOG") : "warn");
  const std::string shared = DUO_SHARED_DIR;
  std::vector<Case> cases;
  if (argc > 1) {
    for (int k = 1; k < argc; ++k)
      cases.push_back({argv[k], argv[k], std::nullopt, false, std::nullopt});
  } else {
    cases = {
        {"lab-8 N=200 net=1.45", shared + "/scenarios/lab-8.yaml", 1.45, false, 200},
        {"lab-8 N=200 auto", shared + "/scenarios/lab-8.yaml", std::nullopt, true, 200},
        {"paper-sim auto", shared + "/scenarios/paper-sim.yaml", std::nullopt, true, std::nullopt}};
  }
  // ipopt: Ipopt iterations over every length tried; conv: the returned plan's half-steps
  // that converged, of all its half-steps (the plan's optimizer report).
  std::printf("%-22s %-10s %5s %7s %10s %9s %9s %9s %9s %7s %6s %8s\n", "case", "status", "N",
              "net_m", "cost", "total_s", "center_s", "base_s", "optim_s", "ipopt", "conv",
              "rss_mb");
  int iterations = 0;
  for (const Case& c : cases) {
    duo::core::Scenario s = duo::core::load_scenario(c.file);
    if (c.net_length) s.net.length = c.net_length;
    if (c.force_auto) s.net.length.reset();
    if (c.N) s.planner.N = c.N;
    duo::core::validate_and_finish(s, c.file);
    if (const char* it = std::getenv("DUO_BENCH_ITERATIONS"))
      s.planner.iterations = std::atoi(it);  // 0: the baseline
    duo::planner::PlanRequestOptions options;
    if (const char* ls = std::getenv("DUO_BENCH_LINEAR_SOLVER")) {
      if (std::string(ls) == "mumps") {
        options.linear_solver = duo::planner::LinearSolver::kMumps;
      } else if (std::string(ls) != "ldlt") {
        duo::log::get("bench")->error("DUO_BENCH_LINEAR_SOLVER must be ldlt or mumps, got {}", ls);
        return 2;
      }
    }
    options.on_progress = [&iterations](const duo::planner::Progress& p) {
      if (p.stage == duo::planner::Stage::kOptimize) ++iterations;
    };
    iterations = 0;
    const duo::core::Plan p = duo::planner::plan(s, options);
    const std::string conv = std::to_string(p.optimizer.converged()) + "/" +
                             std::to_string(p.optimizer.half_steps.size());
    std::printf("%-22s %-10s %5zu %7.3f %10.1f %9.3f %9.3f %9.3f %9.3f %7d %6s %8.1f\n",
                c.label.c_str(), duo::core::to_string(p.status), p.left.size(), p.net_length,
                p.cost.total, p.timing.total, p.timing.centerline, p.timing.baseline,
                p.timing.optimize, iterations, conv.c_str(), peak_rss_mb());
    if (!p.message.empty()) std::printf("    %s\n", p.message.c_str());
    if (const char* dir = std::getenv("DUO_BENCH_OUT")) {  // keep the plans for inspection
      duo::core::save_plan(
          p, std::string(dir) + "/" + s.name + "-" + std::to_string(&c - cases.data()) + ".json");
    }
  }
  return 0;
}
