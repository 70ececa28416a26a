// MRAC's estimate charts: both written, only the mission's own plan from its start drawn,
// the objects in the net marked where their number changes, and a file that cannot be
// written named.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "duo/mission/estimate_plot.hpp"

namespace duo::mission {
namespace {

namespace fs = std::filesystem;

std::vector<EstimateSample> growing_load(unsigned plan_id, double from, double to) {
  std::vector<EstimateSample> out;
  for (double t = from; t <= to; t += 0.1) out.push_back({plan_id, t, 0.01 * t, 0.05 * t});
  return out;
}

TEST(EstimatePlot, WritesThePayloadAndTheDragChartsOfThePlanFromItsStart) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path payload = dir / "duo_mrac_payload_test.svg", drag = dir / "duo_mrac_drag_test.png";
  const fs::path payload_other = dir / "duo_mrac_payload_other.svg";
  const auto left = growing_load(7, -2.0, 30.0);
  const auto right = growing_load(7, -2.0, 30.0);
  plot_estimates(left, right, 7, "lab-8 plan 7", payload, drag);
  EXPECT_GT(fs::file_size(payload), 1000u);
  EXPECT_GT(fs::file_size(drag), 1000u);
  // Another plan's samples are not this mission's: nothing but the axes is drawn.
  plot_estimates(left, right, 8, "lab-8 plan 8", payload_other, drag);
  EXPECT_LT(fs::file_size(payload_other) + 2000, fs::file_size(payload));
  for (const auto& f : {payload, drag, payload_other}) fs::remove(f);
}

TEST(EstimatePlot, MarksEachChangeOfTheObjectsInTheNetOfThePlanFromItsStart) {
  std::vector<EstimateSample> samples = growing_load(7, -1.0, 10.0);
  for (EstimateSample& e : samples) {
    e.objects_in_net = e.plan_time < 2.0 ? 0 : e.plan_time < 6.0 ? 1 : 3;
  }
  samples.front().objects_in_net = 5;     // before the start: not this mission's net
  samples.push_back({8, 11.0, 0, 0, 2});  // another plan's
  const auto markers = objects_in_net_markers(samples, 7);
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_NEAR(markers[0].t, 2.0, 0.11);
  EXPECT_EQ(markers[0].label, "1 in net");
  EXPECT_NEAR(markers[1].t, 6.0, 0.11);
  EXPECT_EQ(markers[1].label, "3 in net");
  // On the robots no simulator counts the objects: no markers at all.
  EXPECT_TRUE(objects_in_net_markers(growing_load(7, 0.0, 5.0), 7).empty());
}

TEST(EstimatePlot, AFileThatCannotBeWrittenIsNamed) {
  const auto left = growing_load(7, 0.0, 5.0);
  try {
    plot_estimates(left, left, 7, "x", "/no/such/dir/p.png", "/no/such/dir/d.png");
    FAIL() << "an unwritable chart was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("payload"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::mission
