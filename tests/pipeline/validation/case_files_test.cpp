// The cases a suite runs (pipeline/validation/case_files): every *.json under the folder, in order,
// without the shared models and the parameter studies.
#include "pipeline/validation/case_files.hpp"

#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace cvs {
namespace {

class SuiteCaseFiles : public test::ScratchDirectoryTest {};

TEST_F(SuiteCaseFiles, EveryCaseInOrderWithoutModelsAndStudies) {
  for (const char* folder : {"b", "a", "models", "studies", "a/models"}) std::filesystem::create_directories(directory_ / folder);
  for (const char* file : {"b/two.json", "a/one.json", "a/notes.txt", "models/dummy.json", "studies/sweep.json", "a/models/x.json"})
    std::ofstream(directory_ / file) << "{}";
  const auto found = find_case_files(directory_);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], directory_ / "a/one.json");
  EXPECT_EQ(found[1], directory_ / "b/two.json");
  EXPECT_EQ(results_path_for(found[0], directory_, "/out"), std::filesystem::path("/out/results/a/one.h5"));
}

TEST_F(SuiteCaseFiles, ALinkedCaseKeepsItsPlaceUnderTheOutFolder) {
  // A case linked in from elsewhere (as the crash-safety test links the committed cases): its
  // results go under <out>/results by the link's path, not where the link points.
  std::filesystem::create_directories(directory_ / "elsewhere/deep");
  std::filesystem::create_directories(directory_ / "cases/verification");
  std::ofstream(directory_ / "elsewhere/deep/pendulum.json") << "{}";
  std::filesystem::create_symlink(directory_ / "elsewhere/deep/pendulum.json", directory_ / "cases/verification/pendulum.json");
  const auto found = find_case_files(directory_ / "cases");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(results_path_for(found[0], directory_ / "cases", directory_ / "out"), directory_ / "out/results/verification/pendulum.h5");
  EXPECT_EQ(results_path_for(directory_ / "elsewhere/deep/pendulum.json", directory_ / "cases", "/out"),
            std::filesystem::path("/out/results/pendulum.h5"));
}

} // namespace
} // namespace cvs
