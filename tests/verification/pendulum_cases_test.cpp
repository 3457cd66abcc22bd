// The report's pendulum validation runs (Sections 4.1, 4.2) against the numbers it prints:
// Table 4-1's pin-spine free fall of CVS runs 2 and 4, the rubber-spine drop's 750 ms and
// -2.6 deg, and the honeycomb rebounds of runs 16, 17, 24 and 25 as Section 4.2.2 describes them.
#include "tests/verification/verification_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cvs {
namespace {

struct TableRow {
  const char* run;
  double time_to_impact_ms, max_rearward_flexion_deg, flexion_at_impact_deg, angular_velocity_deg_s;
};

TEST(ReportTable41, PinSpineFreeFallMatchesCvsRuns2And4) {
  // Table 4-1 (simulation runs 2 and 4; tests 18 and 19: 706 ms, -25/-31.5 deg, 6/-0.5 deg,
  // 157/153 deg/s). The release angle is derived (case notes): the time to impact is held to
  // within 5 ms of the report's 704-708 ms, the angles to 1 deg, the rate to 5 %.
  const TableRow rows[] = {{"2", 708, -5.4, -4.2, 4.6}, {"4", 704, -30.8, -1.0, 155}};
  std::printf("%-6s %22s %22s %22s %22s\n", "run", "time to impact ms", "max rearward deg", "flexion at impact", "UT rate deg/s");
  for (const TableRow& row : rows) {
    const Results results = test::run_committed_case(std::string("torso_pendulum/pin_spine_run") + row.run);
    const double impact_ms = 1000.0 * test::scalar_value(results, "honeycomb.time_of_first_contact");
    const double rearward = test::scalar_value(results, "max_rearward_flexion");
    const double at_impact = test::scalar_value(results, "flexion_at_impact");
    const double rate = test::scalar_value(results, "upper_torso_angular_velocity_at_impact");
    std::printf("%-6s %10.1f (CVS %5.0f) %10.2f (CVS %5.1f) %10.2f (CVS %5.1f) %10.1f (CVS %5.1f)\n", row.run, impact_ms,
                row.time_to_impact_ms, rearward, row.max_rearward_flexion_deg, at_impact, row.flexion_at_impact_deg, rate,
                row.angular_velocity_deg_s);
    EXPECT_GE(impact_ms, 704.0 - 5.0) << "run " << row.run;
    EXPECT_LE(impact_ms, 708.0 + 5.0) << "run " << row.run;
    EXPECT_NEAR(rearward, row.max_rearward_flexion_deg, 1.0) << "run " << row.run;
    EXPECT_NEAR(at_impact, row.flexion_at_impact_deg, 1.0) << "run " << row.run;
    EXPECT_NEAR(rate, row.angular_velocity_deg_s, 0.05 * std::abs(row.angular_velocity_deg_s) + 0.5) << "run " << row.run;
  }
}

double first_crossing(const Results& results, const std::string& channel, double level) {
  const auto crossings = test::upward_crossings(results.time, test::channel_values(results, channel), level);
  if (crossings.empty()) throw std::runtime_error(channel + " never crosses the level");
  return crossings.front();
}

TEST(ReportSection422, RubberSpinePendulumReachesZeroPitchAt750msLikeTheReportsCvsRun) {
  // "If there were no such contact, zero pitch would have occurred at 750 ms."
  const Results results = test::run_committed_case("torso_pendulum/rubber_spine_free_swing");
  const double vertical = first_crossing(results, "pendulum.pitch", 0.0);
  std::printf("rubber spine free swing: zero pitch at %.4f s (report's CVS run: 0.750 s)\n", vertical);
  EXPECT_NEAR(vertical, 0.750, 0.01 * 0.750);
}

TEST(ReportSection422, RubberSpineFullDropStrikesTheHoneycombAtMinus2Point6Degrees) {
  // "Contact with the honeycomb occurred when the pendulum (segment 1) was pitched -2.6 deg."
  // The report's "at a time of 747 ms" does not fit its own 750 ms to zero pitch at 1.98 rad/s;
  // the time is printed for the record and checked against the swing without contact instead.
  const Results results = test::run_committed_case("torso_pendulum/rubber_spine_full_drop");
  const double contact = test::scalar_value(results, "honeycomb.time_of_first_contact");
  const auto& pitch = test::channel_values(results, "pendulum.pitch");
  const std::size_t k = static_cast<std::size_t>(std::lower_bound(results.time.begin(), results.time.end(), contact) - results.time.begin());
  const double pitch_at_contact = pitch[k - 1] + (pitch[k] - pitch[k - 1]) * (contact - results.time[k - 1]) /
                                                     (results.time[k] - results.time[k - 1]);
  std::printf("rubber spine full drop: contact at %.4f s, pendulum pitch %.3f deg (report: -2.6 deg, '747 ms')\n", contact,
              pitch_at_contact);
  EXPECT_NEAR(pitch_at_contact, -2.65, 0.05);
  // Before contact the drop is the free swing: 2.65 deg short of zero pitch at about 2 rad/s.
  const Results free_swing = test::run_committed_case("torso_pendulum/rubber_spine_free_swing");
  const auto& free_pitch = test::channel_values(free_swing, "pendulum.pitch");
  const double free_contact = first_crossing(free_swing, "pendulum.pitch", -2.65);
  EXPECT_NEAR(contact, free_contact, 1e-3);
  EXPECT_LT(free_pitch.front(), -53.9);
}

struct ReboundPeak {
  double peak = 0.0; // lb
  double time = 0.0; // s
};

// The first rebound: after the first crush unloads (the force below 5 % of its peak), the
// largest force before it unloads again.
ReboundPeak first_rebound(const Results& results) {
  const auto& force = test::channel_values(results, "honeycomb.force");
  const double crush = *std::max_element(force.begin(), force.end());
  std::size_t k = static_cast<std::size_t>(std::max_element(force.begin(), force.end()) - force.begin());
  while (k < force.size() && force[k] > 0.05 * crush) ++k;
  while (k < force.size() && force[k] <= 0.05 * crush) ++k;
  ReboundPeak rebound;
  for (; k < force.size() && force[k] > 0.05 * crush; ++k)
    if (force[k] > rebound.peak) rebound = {force[k], results.time[k]};
  return rebound;
}

TEST(ReportSection422, HoneycombRebounds) {
  // Figure 4-9: runs 16 and 17 (G = 0.954, 0.934) rebound at 108 and 118 ms with peaks of about
  // 700 lb against about 300 lb measured; Figure 4-10: runs 24 and 25 with the 100 lb friction
  // panel bring the first rebound peak towards the measured one.
  const char* runs[] = {"16", "17", "24", "25"};
  ReboundPeak rebounds[4];
  for (int r = 0; r < 4; ++r) {
    const Results results = test::run_committed_case(std::string("torso_pendulum/rubber_spine_run") + runs[r]);
    rebounds[r] = first_rebound(results);
    const auto& force = test::channel_values(results, "honeycomb.force");
    std::printf("run %s: crush force %.0f lb, first rebound %.0f lb at %.1f ms\n", runs[r],
                *std::max_element(force.begin(), force.end()), rebounds[r].peak, 1000.0 * rebounds[r].time);
  }
  std::printf("report: runs 16 and 17 rebound at 108 and 118 ms, about 700 lb (measured about 300 lb)\n");
  // Smaller G, later rebound, as the report found.
  EXPECT_GT(rebounds[1].time, rebounds[0].time + 0.005);
  for (int r = 0; r < 2; ++r) EXPECT_NEAR(rebounds[r].peak, 700.0, 0.25 * 700.0) << "run " << runs[r];
  EXPECT_NEAR(rebounds[0].time, 0.108, 0.010);
  EXPECT_NEAR(rebounds[1].time, 0.118, 0.010);
  // The friction panel halves the rebound, towards the measured 300 lb.
  for (int r = 2; r < 4; ++r) EXPECT_LT(rebounds[r].peak, 0.6 * rebounds[0].peak) << "run " << runs[r];
}

} // namespace
} // namespace cvs

namespace cvs {
namespace {

TEST(PendulumCases, WriteTheChannelsTheReportPlotsUnderItsNames) {
  // Figures 4-3 and 4-9 to 4-14 and Table 4-1: what each family must put in its results.
  const std::vector<std::pair<std::string, std::vector<std::string>>> families = {
      {"head_neck_pendulum/head_0deg_test8",
       {"honeycomb.force", "pendulum.accel.x", "head.accel.x", "head.accel.y", "head.accel.z", "head.accel.r",
        "head.theta", "head.phi", "head.theta_plus_phi"}},
      {"torso_pendulum/rubber_spine_run25",
       {"honeycomb.force", "pendulum.accel.x", "chest.accel.x", "chest.accel.z", "chest.accel.r", "chest.angle_rel_pendulum"}},
      {"torso_pendulum/pin_spine_run8",
       {"honeycomb.force", "pendulum.accel.x", "chest.accel.x", "chest.accel.z", "chest.accel.r", "spine.flexion"}}};
  for (const auto& [path, channels] : families) {
    const Results results = test::run_committed_case(path);
    for (const auto& name : channels) {
      const Channel* channel = results.find_channel(name);
      ASSERT_NE(channel, nullptr) << path << ": " << name;
      EXPECT_EQ(channel->values.size(), results.time.size()) << path << ": " << name;
      EXPECT_TRUE(std::all_of(channel->values.begin(), channel->values.end(), [](double v) { return std::isfinite(v); }))
          << path << ": " << name;
    }
  }
}

TEST(PendulumCases, HeadNeckImpactStopsThePendulumAndSwingsTheHeadForward) {
  // The report's description of the head/neck test (Section 4.1.1): the honeycomb stops the
  // pendulum, which then moves back slightly, while the head swings on relative to it.
  const Results results = test::run_committed_case("head_neck_pendulum/head_0deg_test8");
  const auto& pitch = test::channel_values(results, "pendulum.pitch");
  const double furthest = *std::max_element(pitch.begin(), pitch.end());
  EXPECT_LT(pitch.back(), furthest); // it moved back
  const auto& rotation = test::channel_values(results, "head.theta_plus_phi");
  EXPECT_LT(*std::min_element(rotation.begin(), rotation.end()), -30.0); // head flexes forward
  std::printf("head/neck 0 deg: head rotation against the arm down to %.1f deg, peak head acceleration %.1f g\n",
              *std::min_element(rotation.begin(), rotation.end()), test::scalar_value(results, "peak_head_acceleration"));
}

} // namespace
} // namespace cvs
