// The XDMF beside a results file, read back with the XDMF library ParaView's XDMF3 readers are
// built on (libxdmf): one grid per kinematic frame at its time, the segments' centres and
// attitudes and every channel's value at the frame's sample, the same doubles as the run's, with
// no other file; a run without frames gives a point per output sample; a case run writes the
// XDMF beside its results.
#include "pipeline/run/results_xdmf.hpp"

#include "pipeline/run/run_case.hpp"
#include "tests/reports/report_test_support.hpp"
#include "tests/test_support/free_ball_case.hpp"

#include <XdmfAttribute.hpp>
#include <XdmfDomain.hpp>
#include <XdmfGeometry.hpp>
#include <XdmfGridCollection.hpp>
#include <XdmfInformation.hpp>
#include <XdmfReader.hpp>
#include <XdmfTime.hpp>
#include <XdmfUnstructuredGrid.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace cvs {
namespace results_xdmf_test {

using report_test::ScratchDirectory;
namespace fs = std::filesystem;

// Two segments over 11 output samples (1 ms apart), with frames every 5 ms, every number distinct.
Results two_segment_results() {
  Results results;
  results.case_name = "two & segments";
  Channel force{"belt.lap_left.force", "N", "", "", {}}, angle{"neck<flexion>", "deg", "", "", {}};
  for (int k = 0; k <= 10; ++k) {
    results.time.push_back(1e-3 * k);
    force.values.push_back(100.0 + k);
    angle.values.push_back(-2.5 * k);
  }
  results.channels = {force, angle};
  results.kinematics.segments = {"HEAD", "NECK"};
  for (int f = 0; f < 3; ++f) {
    KinematicFrame frame;
    frame.time = 5e-3 * f;
    for (int s = 0; s < 2; ++s) {
      frame.positions.push_back({0.1 * f + s, 0.2 * f - s, 0.3 * f + 10.0 * s});
      std::array<double, 9> attitude{};
      for (int i = 0; i < 9; ++i) attitude[i] = 100.0 * f + 10.0 * s + i;
      frame.attitudes.push_back(attitude);
    }
    results.kinematics.frames.push_back(frame);
  }
  return results;
}

shared_ptr<XdmfGridCollection> read_collection(const fs::path& file) {
  const auto domain = shared_dynamic_cast<XdmfDomain>(XdmfReader::New()->read(file.string()));
  EXPECT_TRUE(domain);
  EXPECT_EQ(domain->getNumberGridCollections(), 1u);
  return domain->getGridCollection(0);
}

shared_ptr<XdmfAttribute> attribute_named(const shared_ptr<XdmfUnstructuredGrid>& grid, const std::string& name) {
  const auto attribute = grid->getAttribute(name);
  EXPECT_TRUE(attribute) << "no attribute " << name;
  if (attribute) attribute->read();
  return attribute;
}

TEST(ResultsXdmf, LibxdmfReadsEachFrameWithTheSegmentsAndChannelsAloneBitForBit) {
  ScratchDirectory scratch;
  const Results results = two_segment_results();
  write_results_xdmf(results, scratch.path() / "run.h5"); // no HDF5 file is needed
  ASSERT_TRUE(fs::exists(scratch.path() / "run.xdmf"));

  const auto collection = read_collection(scratch.path() / "run.xdmf");
  EXPECT_EQ(collection->getType(), XdmfGridCollectionType::Temporal());
  ASSERT_EQ(collection->getNumberUnstructuredGrids(), 3u);
  ASSERT_TRUE(collection->getInformation("segments"));
  EXPECT_EQ(collection->getInformation("segments")->getValue(), "HEAD NECK");
  for (unsigned f = 0; f < 3; ++f) {
    const auto grid = collection->getUnstructuredGrid(f);
    EXPECT_DOUBLE_EQ(grid->getTime()->getValue(), 5e-3 * f);
    const auto geometry = grid->getGeometry();
    geometry->read();
    ASSERT_EQ(geometry->getNumberPoints(), 2u);
    for (unsigned s = 0; s < 2; ++s)
      for (unsigned i = 0; i < 3; ++i)
        EXPECT_EQ(geometry->getValue<double>(3 * s + i), results.kinematics.frames[f].positions[s][i]) << f << " " << s;
    const auto attitude = attribute_named(grid, "attitude");
    EXPECT_EQ(attitude->getType(), XdmfAttributeType::Tensor());
    ASSERT_EQ(attitude->getSize(), 18u);
    for (unsigned j = 0; j < 18; ++j) EXPECT_EQ(attitude->getValue<double>(j), results.kinematics.frames[f].attitudes[j / 9][j % 9]);
    EXPECT_EQ(attribute_named(grid, "segment")->getValue<int>(1), 1);
    // Frame f stands at output sample 5f; the channels' names kept, escaped in the XML.
    const auto force = attribute_named(grid, "belt.lap_left.force");
    EXPECT_EQ(force->getCenter(), XdmfAttributeCenter::Grid());
    EXPECT_EQ(force->getValue<double>(0), 100.0 + 5 * f);
    EXPECT_EQ(attribute_named(grid, "neck<flexion>")->getValue<double>(0), -12.5 * f);
  }
}

TEST(ResultsXdmf, WithoutFramesAPointPerOutputSampleAtMostTheLimit) {
  Results results = two_segment_results();
  results.kinematics = {};
  EXPECT_EQ(xdmf_sample_indices(results).size(), 11u);
  const std::vector<std::size_t> every_third = xdmf_sample_indices(results, 4);
  EXPECT_EQ(every_third, (std::vector<std::size_t>{0, 3, 6, 9}));

  ScratchDirectory scratch;
  const fs::path file = scratch.path() / "static.h5";
  write_results_xdmf(results, file);
  const auto collection = read_collection(xdmf_path_of(file));
  ASSERT_EQ(collection->getNumberUnstructuredGrids(), 11u);
  const auto grid = collection->getUnstructuredGrid(7);
  EXPECT_DOUBLE_EQ(grid->getTime()->getValue(), 7e-3);
  EXPECT_EQ(attribute_named(grid, "belt.lap_left.force")->getValue<double>(0), 107.0);
}

TEST(ResultsXdmf, ACaseRunWritesItBesideItsResults) {
  ScratchDirectory scratch;
  const fs::path case_file = scratch.path() / "ball.json";
  std::ofstream(case_file) << test::free_ball_case("ball", 386.088, 0.05).dump(2);
  const CaseRun run = run_case(case_file, scratch.path() / "results" / "ball.h5");
  ASSERT_TRUE(run.succeeded) << run.error;
  ASSERT_TRUE(run.results);
  const Results& results = *run.results;
  const auto collection = read_collection(scratch.path() / "results" / "ball.xdmf");
  ASSERT_GT(results.kinematics.frames.size(), 2u);
  ASSERT_EQ(collection->getNumberUnstructuredGrids(), results.kinematics.frames.size());
  const auto last = collection->getUnstructuredGrid(collection->getNumberUnstructuredGrids() - 1);
  last->getGeometry()->read();
  EXPECT_EQ(last->getGeometry()->getValue<double>(2), results.kinematics.frames.back().positions[0][2]);
  // The channel at the last frame.
  EXPECT_EQ(attribute_named(last, "ball.z")->getValue<double>(0), results.find_channel("ball.z")->values.back());
}

} // namespace results_xdmf_test
} // namespace cvs
