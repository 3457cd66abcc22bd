// The static air-bag cases of the report's Section 4.3 (cases/airbag_static/): the bag's volume
// the report gives, the symmetric penetrations of configuration 2 the report states, the gas law
// and the force balance at every stroke, the report's "less than 5 percent" volume fall, and the
// loader's errors for bag input.
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"
#include "tests/test_support/result_channels.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

namespace cvs {
namespace {

namespace fs = std::filesystem;
const fs::path cases = test::source_directory / "cases/airbag_static";
constexpr double ambient_psi = 14.696, bag_weight_lb = 0.5;

using test::channel;

double sample_at(const Results& results, const std::string& name, double time) {
  for (std::size_t k = 0; k < results.time.size(); ++k)
    if (std::abs(results.time[k] - time) < 1e-9) return channel(results, name)[k];
  throw std::runtime_error("no sample at the time");
}

Results run(const std::string& file) { return simulate(load_case(cases / file).model); }

class AirbagStaticCases : public testing::TestWithParam<std::string> {};

TEST_P(AirbagStaticCases, BagHoldsTheReportsVolumeTheIsothermalGasLawAndTheForceBalanceAtEveryStroke) {
  const Results results = run(GetParam());
  // Report Section 4.3: 4/3 pi 10 10 15 = 6283 in^3.
  const double free_volume = channel(results, "bag.volume")[0] + channel(results, "bag.penetration_volume")[0];
  EXPECT_NEAR(free_volume, 4.0 / 3.0 * std::numbers::pi * 10 * 10 * 15, 1e-6);
  EXPECT_NEAR(free_volume, 6283.0, 0.5);
  const auto& pressure = channel(results, "bag.pressure");
  const auto& volume = channel(results, "bag.volume");
  const double invariant = (pressure[0] + ambient_psi) * volume[0];
  constexpr double newtons_per_pound = 4.4482216152605;
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    EXPECT_NEAR((pressure[k] + ambient_psi) * volume[k] / invariant, 1.0, 1e-9) << results.time[k];
    // The support carries the penetrator's push and the bag's weight.
    const double support_lb = channel(results, "support.force")[k] / newtons_per_pound;
    EXPECT_NEAR(support_lb, channel(results, "penetrator.force")[k] + bag_weight_lb, 1e-6) << results.time[k];
  }
  // Loading and unloading meet: a closed bag without fabric effects is elastic.
  EXPECT_NEAR(sample_at(results, "penetrator.force", 6.0), sample_at(results, "penetrator.force", 138.0), 1e-6);
  EXPECT_NEAR(pressure.back(), pressure.front(), 1e-9);
  EXPECT_GT(sample_at(results, "penetrator.force", 12.0), 20.0);
}

INSTANTIATE_TEST_SUITE_P(Cases, AirbagStaticCases,
                         testing::Values("configuration_1_031psi.json", "configuration_1_070psi.json",
                                         "configuration_2_031psi.json", "configuration_2_057psi.json"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.size() - 5);
                         });

TEST(AirbagStaticConfigurationTwo, HemispheresPenetrateEquallyHalfTheStrokeAsTheReportSays) {
  for (const char* file : {"configuration_2_031psi.json", "configuration_2_057psi.json"}) {
    const Results results = run(file);
    double previous_gap = 1.0;
    for (const double time : {4.0, 8.0, 12.0}) {
      const double stroke = sample_at(results, "penetrator.stroke", time);
      const double top = sample_at(results, "penetrator.depth", time);
      const double bottom = sample_at(results, "support.depth", time) / 0.0254;
      // Equal but for the 0.5 lb bag the lower one also carries: 0.044 in at a 2 in stroke at
      // 0.31 psi, less as the pressure force grows against the weight.
      const double gap = bottom - top;
      EXPECT_GT(gap, 0.0) << file << " at " << time << " s";
      EXPECT_LT(gap, 0.05) << file << " at " << time << " s";
      EXPECT_LT(gap, previous_gap) << file << " at " << time << " s";
      previous_gap = gap;
      EXPECT_NEAR(top + bottom, stroke, 0.06) << file << " at " << time << " s";
    }
  }
}

TEST(AirbagStaticConfigurationTwo, VolumeFallsByLessThanTheReportsFivePercentAtTheMaximumPenetration) {
  // Section 4.3: "the percent reduction of bag volume was not very great in the tests (less than
  // 5 percent for the maximum penetration)"; the model's fall, too large by the report, is still below it.
  for (const char* file : {"configuration_2_031psi.json", "configuration_2_057psi.json"}) {
    const Results results = run(file);
    const double fall = -sample_at(results, "bag.relative_volume_change", 12.0);
    RecordProperty(std::string(file) + "_fall", ::testing::PrintToString(fall));
    EXPECT_GT(fall, 0.03) << file;
    EXPECT_LT(fall, 0.05) << file;
  }
}

class AirbagCaseErrors : public test::ScratchDirectoryTest {
 protected:
  // The CaseError of the configuration-1 case with one change.
  std::string error_with(void (*change)(nlohmann::json&)) {
    nlohmann::json text = test::read_json(cases / "configuration_1_031psi.json");
    change(text);
    const fs::path file = write_json("case.json", text);
    try {
      load_case(file);
    } catch (const CaseError& error) {
      const std::string message = error.what();
      return message.substr(message.find(": ") + 2);
    }
    return "loaded";
  }
};

TEST_F(AirbagCaseErrors, NameThePointerAndWhatIsExpected) {
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["solver"].erase("analysis"); }),
            "/prescribed_motions: prescribed motions drive the quasi-static analysis only so far: set \"solver\": "
            "{\"analysis\": \"quasi_static\"}");
  // An inflating bag (Section 5.2) and what goes with it.
  EXPECT_EQ(error_with([](nlohmann::json& t) {
              t["airbags"][0].erase("initial_gauge_pressure");
              t["airbags"][0]["inflation"] = {{"deployment_point", {0, 0, 0}}, {"supply_gauge_pressure", 3000},
                                              {"cylinder_volume", 126.1}, {"throat_area", 0.94}, {"temperature_rankine", 530}};
            }),
            "/airbags/0/inflation: an inflating bag needs the dynamic analysis (its gas supply runs in time)");
  EXPECT_EQ(error_with([](nlohmann::json& t) {
              t["airbags"][0]["inflation"] = {{"deployment_point", {0, 0, 0}}};
            }),
            "/airbags/0/initial_gauge_pressure: an inflating bag starts empty: give inflation or initial_gauge_pressure, "
            "not both");
  EXPECT_EQ(error_with([](nlohmann::json& t) {
              t["airbags"][0].erase("initial_gauge_pressure");
              t["airbags"][0]["inflation"] = {{"deployment_point", {0, 0, 0}}, {"supply_gauge_pressure", 3000},
                                              {"cylinder_volume", 126.1}, {"throat_area", 0.94}};
            }),
            "/airbags/0/inflation: give the supply's temperature as temperature_rankine or temperature_kelvin");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["airbags"][0]["vent"] = {{"area", 2}}; }),
            "/airbags/0/vent: a vent belongs to an inflating bag (its gas's temperature sets the orifice's density)");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["airbags"][0]["initial_gauge_pressure"] = "high"; }),
            "/airbags/0/initial_gauge_pressure: expected a number");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["airbags"][0]["initial_gauge_pressure"] = 0; }),
            "/airbags/0/initial_gauge_pressure: expected a positive gauge pressure (a pre-inflated bag)");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["airbags"][0]["contacts"][1]["ellipsoid"] = "cone"; }),
            "/airbags/0/contacts/1/ellipsoid: segment \"PENETRATOR\" has no ellipsoid \"cone\"");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["airbags"][0]["contacts"][0]["plane"] = "table"; }),
            "/airbags/0/contacts/0/plane: unknown plane \"table\"");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["outputs"][1]["contact"] = "floor"; }),
            "/outputs/1/contact: air bag \"bag\" has no contact \"floor\"");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["prescribed_motions"][0]["time"][2] = 5; }),
            "/prescribed_motions/0/time/2: times must increase");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["airbags"][0]["polytropic_exponent"] = 2; }),
            "/airbags/0/polytropic_exponent: expected a polytropic exponent from 1 (isothermal) to 1.67");
  EXPECT_EQ(error_with([](nlohmann::json& t) { t["outputs"][1]["unit"] = "psi"; }),
            "/outputs/1/unit: unit \"psi\" does not fit component \"force\" (expected one of: SI, N, lb); give it in "
            "another output, or use SI");
}

} // namespace
} // namespace cvs
