// A latched /duo/plan from a freshly started writer reaches every reader (issue 13, "Plans that
// go missing"): two long-lived reader processes, and one fresh writer process per round that
// waits until it has matched both, publishes one plan and exits, as a one-shot command would.
// A writer matches a reader before that reader has matched it: the reader drops the first
// DATA, and only the writer's next heartbeat repairs it, so a writer that left at once lost the
// plan (docs/middleware.md, "Leaving"). Enough rounds to catch the loss seen before the fix
// (12 of 144 deliveries in the issue, 2 of 60 and 33 of 40 here): at 3 % a loss, 100
// deliveries all arrive with probability 0.97^100 < 5 %.
#include <gtest/gtest.h>

#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {
using namespace std::chrono_literals;
using duo::test::Process;

std::string program(const std::string& name) { return std::string(DUO_TEST_BIN_DIR) + "/" + name; }

bool has_plan(const Process& reader, int id) {
  return reader.out().find("\nplan " + std::to_string(id) + " ") != std::string::npos;
}

//! Runs `rounds` fresh writers of `points`-point plans against two readers; returns how many
//! of the 2 * rounds deliveries arrived, and names the misses in `misses`.
int deliveries(int rounds, int points, std::string& misses) {
  duo::test::DomainLease domain;
  const std::string d = std::to_string(domain.id());
  Process a({program("services_plan_reader"), "--domain", d, "--name", "reader_a"});
  Process b({program("services_plan_reader"), "--domain", d, "--name", "reader_b"});
  EXPECT_TRUE(duo::test::wait_until(
      [&] { return a.out().find("ready") == 0 && b.out().find("ready") == 0; }, 15s))
      << a.err() << b.err();
  int delivered = 0;
  for (int id = 1; id <= rounds; ++id) {
    Process writer({program("services_plan_writer"), "--domain", d, "--plan-id", std::to_string(id),
                    "--points", std::to_string(points), "--readers", "2", "--leave"});
    const auto code = writer.wait(20s);
    if (code != std::optional<int>(0) ||
        writer.out().find("published " + std::to_string(id)) == std::string::npos) {
      ADD_FAILURE() << "writer " << id << " did not publish and exit: " << writer.err();
      continue;
    }
    // The writer is gone: what has not arrived within a few seconds never will.
    duo::test::wait_until([&] { return has_plan(a, id) && has_plan(b, id); }, 3s);
    for (const auto* r : {&a, &b}) {
      if (has_plan(*r, id)) {
        ++delivered;
      } else {
        misses += " plan " + std::to_string(id) + (r == &a ? " to a;" : " to b;");
      }
    }
  }
  return delivered;
}

TEST(LatchedPlan, EveryFreshWritersPlanOf200PointsReachesBothReaders) {
  std::string misses;
  const int rounds = 50;
  const int got = deliveries(rounds, 200, misses);
  RecordProperty("delivered", std::to_string(got) + " of " + std::to_string(2 * rounds));
  EXPECT_EQ(got, 2 * rounds) << "missed:" << misses;
}

TEST(LatchedPlan, EveryFreshWritersPlanOf10000PointsReachesBothReaders) {
  std::string misses;
  const int rounds = 20;
  const int got = deliveries(rounds, 10000, misses);
  RecordProperty("delivered", std::to_string(got) + " of " + std::to_string(2 * rounds));
  EXPECT_EQ(got, 2 * rounds) << "missed:" << misses;
}

}  // namespace
