// The study page (reports/study_page): the inputs, each output's Sobol indices with their
// intervals or its Morris elementary effects, a scatter plot per output and input drawn by gnuplot, and a rewrite that drops the
// plots the new page does not show.
#include "reports/study_page.hpp"

#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace cvs {
namespace {

class StudyPage : public test::ScratchDirectoryTest {};

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_F(StudyPage, ShowsTheInputsTheIndicesAndAScatterPlotPerOutputAndInput) {
  Study study;
  study.name = "made_up";
  study.description = "Indices given, not computed.";
  for (const char* name : {"r", "g"}) {
    StudyInput input;
    input.name = name;
    input.pointer = std::string("/functions/") + name + "/constant";
    input.low = 0.0;
    input.high = 1.0;
    study.inputs.push_back(input);
  }
  StudyResults results;
  results.study = "made_up";
  results.case_file = "cases/x.json";
  results.input_names = {"r", "g"};
  results.output_labels = {"scalar:peak"};
  for (int k = 0; k < 20; ++k) results.runs.push_back({{0.05 * k, 1.0 - 0.05 * k}, {2.0 * k}, "", true});
  SobolIndices indices;
  indices.first_order = {{0.612, 0.5, 0.7}, {0.25, 0.2, 0.3}};
  indices.total = {{0.75, 0.7, 0.8}, {0.388, 0.3, 0.45}};
  indices.variance = 3.5;
  indices.rows_used = 20;
  results.indices = {indices};
  results.index_errors = {""};
  write_study_page(study, results, directory_ / "page");
  const std::string html = text_of(directory_ / "page" / "index.html");
  EXPECT_NE(html.find("Study made_up"), std::string::npos);
  EXPECT_NE(html.find("/functions/r/constant"), std::string::npos);
  EXPECT_NE(html.find("0.612 [0.500, 0.700]"), std::string::npos) << "first order of r with its interval";
  EXPECT_NE(html.find("0.388 [0.300, 0.450]"), std::string::npos) << "total of g with its interval";
  for (const char* plot : {"plots/scatter-scalar_peak-r.svg", "plots/scatter-scalar_peak-g.svg"}) {
    EXPECT_NE(html.find(plot), std::string::npos) << plot;
    EXPECT_NE(text_of(directory_ / "page" / plot).find("<svg"), std::string::npos) << plot;
  }
  // A page with one input fewer: its plot goes.
  study.inputs.pop_back();
  results.input_names.pop_back();
  for (StudyRun& run : results.runs) run.inputs.pop_back();
  results.indices.clear();
  results.index_errors.clear();
  write_study_page(study, results, directory_ / "page");
  EXPECT_TRUE(std::filesystem::exists(directory_ / "page" / "plots/scatter-scalar_peak-r.svg"));
  EXPECT_FALSE(std::filesystem::exists(directory_ / "page" / "plots/scatter-scalar_peak-g.svg"));
  EXPECT_EQ(text_of(directory_ / "page" / "index.html").find("Sobol indices"), std::string::npos) << "not a Saltelli design";
  // A Morris design's elementary effects, in the output's units.
  ElementaryEffects effects;
  effects.mean = {-1250.0};
  effects.mean_absolute = {{1250.0, 1100.0, 1400.0}};
  effects.standard_deviation = {37.5};
  effects.effects_used = {19};
  results.effects = {effects};
  results.index_errors = {""};
  write_study_page(study, results, directory_ / "page");
  const std::string morris = text_of(directory_ / "page" / "index.html");
  EXPECT_NE(morris.find("Morris elementary effects"), std::string::npos);
  EXPECT_NE(morris.find("1250 [1100, 1400]"), std::string::npos) << "mu* of r with its interval";
  EXPECT_NE(morris.find("37.5"), std::string::npos) << "sigma of r";
}

} // namespace
} // namespace cvs
