// The once-a-second loop of duo topic hz, bw and delay.
#include <chrono>
#include <iostream>

#include "command.hpp"

namespace duo::cli {

void report_each_second(int count, const std::function<SecondReport()>& report) {
  using Clock = std::chrono::steady_clock;
  app::install_signal_handlers();
  int reports = 0;
  // On a fixed grid, so that the time spent printing does not drift the reports.
  auto next = Clock::now() + std::chrono::seconds(1);
  while (!app::wait_for_shutdown(
      std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()))) {
    next += std::chrono::seconds(1);
    const SecondReport r = report();
    if (r.text.empty()) continue;
    std::cout << r.text << std::flush;
    if (count > 0 && r.counts && ++reports >= count) return;
  }
}

}  // namespace duo::cli
