#include "pipeline/run/results_file.hpp"

#include "pipeline/version.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace cvs {
namespace {

namespace fs = std::filesystem;

// A results set with everything the layout holds.
Results results_to_write() {
  Results results;
  results.case_name = "compound_pendulum";
  results.time = {0.0, 0.001, 0.002, 0.003};
  results.channels = {
      {"pendulum.pitch", "deg", "pendulum pitch angle", "segment PEND", {-54.0, -53.9, -53.5, -52.8}},
      {"joint.P.force.x", "lb", "force of the parent on the child, x", "joint P", {1.5, 2.5, 3.5, 4.5}},
      {"energy.total", "J", "total energy \xc2\xb0 (UTF-8)", "model", {10.0, 10.0, 9.999, 9.998}},
      {"a_channel_written_last", "", "", "", {0.0, 0.0, 0.0, 0.0}},
  };
  results.scalars = {
      {"peak.head.acceleration", 61.25, "g", "peak resultant head acceleration"},
      {"hic", 412.0, "", "head injury criterion"},
  };
  results.solver.method = "adams";
  results.solver.relative_tolerance = 1e-8;
  results.solver.absolute_tolerance = 1e-10;
  results.solver.steps = 1234;
  results.solver.rhs_evaluations = 5678;
  results.solver.events = 3;
  results.solver.reinitializations = 2;
  results.solver.wall_seconds = 0.125;
  results.messages = {"joint LH: stop reached", "second warning"};
  return results;
}

ResultsMetadata sample_metadata() {
  return {"compound_pendulum", std::string(64, 'a'), "v1.2-3-gabcdef0-dirty", "2024-05-01T12:34:56Z"};
}

void expect_same_results(const Results& expected, const Results& actual) {
  EXPECT_EQ(actual.case_name, expected.case_name);
  EXPECT_EQ(actual.time, expected.time);
  ASSERT_EQ(actual.channels.size(), expected.channels.size());
  for (std::size_t i = 0; i < expected.channels.size(); ++i) {
    SCOPED_TRACE(expected.channels[i].name);
    EXPECT_EQ(actual.channels[i].name, expected.channels[i].name);
    EXPECT_EQ(actual.channels[i].unit, expected.channels[i].unit);
    EXPECT_EQ(actual.channels[i].description, expected.channels[i].description);
    EXPECT_EQ(actual.channels[i].source, expected.channels[i].source);
    EXPECT_EQ(actual.channels[i].values, expected.channels[i].values);
  }
  ASSERT_EQ(actual.scalars.size(), expected.scalars.size());
  for (std::size_t i = 0; i < expected.scalars.size(); ++i) {
    SCOPED_TRACE(expected.scalars[i].name);
    EXPECT_EQ(actual.scalars[i].name, expected.scalars[i].name);
    EXPECT_EQ(actual.scalars[i].value, expected.scalars[i].value);
    EXPECT_EQ(actual.scalars[i].unit, expected.scalars[i].unit);
    EXPECT_EQ(actual.scalars[i].description, expected.scalars[i].description);
  }
  EXPECT_EQ(actual.solver.method, expected.solver.method);
  EXPECT_EQ(actual.solver.relative_tolerance, expected.solver.relative_tolerance);
  EXPECT_EQ(actual.solver.absolute_tolerance, expected.solver.absolute_tolerance);
  EXPECT_EQ(actual.solver.steps, expected.solver.steps);
  EXPECT_EQ(actual.solver.rhs_evaluations, expected.solver.rhs_evaluations);
  EXPECT_EQ(actual.solver.events, expected.solver.events);
  EXPECT_EQ(actual.solver.reinitializations, expected.solver.reinitializations);
  EXPECT_EQ(actual.solver.wall_seconds, expected.solver.wall_seconds);
  EXPECT_EQ(actual.messages, expected.messages);
}

// Each test works in its own fresh directory under the system temporary directory.
class ResultsFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() /
                 ("cvs_results_file_test_" + std::to_string(getpid()) + "_" + test->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(directory_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(directory_, ignored);
  }

  // Names of leftover temporary files anywhere under the test directory.
  std::vector<std::string> temporary_files() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(directory_))
      if (entry.path().filename().string().find(".tmp.") != std::string::npos)
        found.push_back(entry.path().string());
    return found;
  }

  fs::path directory_;
};

TEST_F(ResultsFileTest, RoundTripKeepsEverythingInOrder) {
  const fs::path file = directory_ / "pendulum.h5";
  const Results written = results_to_write();
  write_results_file(written, sample_metadata(), file);

  ResultsMetadata metadata;
  const Results read = read_results_file(file, &metadata);
  expect_same_results(written, read);
  EXPECT_EQ(metadata.case_name, "compound_pendulum");
  EXPECT_EQ(metadata.case_sha256, std::string(64, 'a'));
  EXPECT_EQ(metadata.code_version, "v1.2-3-gabcdef0-dirty");
  EXPECT_EQ(metadata.created_utc, "2024-05-01T12:34:56Z");
  EXPECT_TRUE(temporary_files().empty());
}

TEST_F(ResultsFileTest, EmptyResultsRoundTrip) {
  const fs::path file = directory_ / "empty.h5";
  Results written;
  written.case_name = "nothing";
  write_results_file(written, {}, file);
  expect_same_results(written, read_results_file(file));
}

TEST_F(ResultsFileTest, EmptyMetadataFieldsGetDefaults) {
  const fs::path file = directory_ / "defaults.h5";
  write_results_file(results_to_write(), {}, file);
  ResultsMetadata metadata;
  read_results_file(file, &metadata);
  EXPECT_EQ(metadata.case_name, "compound_pendulum");
  EXPECT_EQ(metadata.case_sha256, "");
  EXPECT_EQ(metadata.code_version, code_version());
  EXPECT_TRUE(std::regex_match(metadata.created_utc, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << metadata.created_utc;
}

TEST_F(ResultsFileTest, CreatesParentDirectories) {
  const fs::path file = directory_ / "out" / "results" / "case.h5";
  write_results_file(results_to_write(), sample_metadata(), file);
  EXPECT_TRUE(fs::is_regular_file(file));
  EXPECT_TRUE(temporary_files().empty());
}

TEST_F(ResultsFileTest, OverwritesAnExistingFile) {
  const fs::path file = directory_ / "case.h5";
  write_results_file(results_to_write(), sample_metadata(), file);
  Results second = results_to_write();
  second.messages = {"rerun"};
  write_results_file(second, sample_metadata(), file);
  EXPECT_EQ(read_results_file(file).messages, std::vector<std::string>{"rerun"});
  EXPECT_TRUE(temporary_files().empty());
}

TEST_F(ResultsFileTest, TargetIsADirectoryThrowsAndLeavesNoTemporaryFile) {
  const fs::path target = directory_ / "taken.h5";
  fs::create_directory(target);
  try {
    write_results_file(results_to_write(), sample_metadata(), target);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_TRUE(temporary_files().empty());
}

TEST_F(ResultsFileTest, ParentIsARegularFileThrows) {
  const fs::path blocker = directory_ / "blocker";
  std::ofstream(blocker) << "not a directory";
  EXPECT_THROW(write_results_file(results_to_write(), sample_metadata(), blocker / "case.h5"), std::runtime_error);
  EXPECT_TRUE(temporary_files().empty());
}

TEST_F(ResultsFileTest, UnwritableDirectoryThrows) {
  if (geteuid() == 0) GTEST_SKIP() << "root writes into any directory";
  const fs::path locked = directory_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(write_results_file(results_to_write(), sample_metadata(), locked / "case.h5"), std::runtime_error);
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_TRUE(temporary_files().empty());
}

// A failure halfway through writing must leave the previous good file as it was.
TEST_F(ResultsFileTest, FailedWriteDoesNotClobberTheExistingFile) {
  const fs::path file = directory_ / "case.h5";
  const Results good = results_to_write();
  write_results_file(good, sample_metadata(), file);

  Results bad = results_to_write();
  bad.channels.push_back({"has/slash", "m", "", "", {1.0, 2.0, 3.0, 4.0}});
  try {
    write_results_file(bad, sample_metadata(), file);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("has/slash"), std::string::npos) << message;
  }
  EXPECT_TRUE(temporary_files().empty());
  expect_same_results(good, read_results_file(file));
}

TEST_F(ResultsFileTest, ChannelLengthMustMatchTime) {
  Results results = results_to_write();
  results.channels[1].values.pop_back();
  const fs::path file = directory_ / "case.h5";
  EXPECT_THROW(write_results_file(results, sample_metadata(), file), std::runtime_error);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(temporary_files().empty());
}

TEST_F(ResultsFileTest, DuplicateChannelNamesThrow) {
  Results results = results_to_write();
  results.channels.push_back(results.channels.front());
  EXPECT_THROW(write_results_file(results, sample_metadata(), directory_ / "case.h5"), std::runtime_error);
  EXPECT_TRUE(temporary_files().empty());
}

TEST_F(ResultsFileTest, ReadingAMissingFileNamesIt) {
  const fs::path file = directory_ / "absent.h5";
  try {
    read_results_file(file);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
}

TEST_F(ResultsFileTest, ReadingAFileWithoutTheLayoutNamesWhatIsMissing) {
  const fs::path file = directory_ / "foreign.h5";
  const hid_t handle = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(handle, 0);
  H5Fclose(handle);
  try {
    read_results_file(file);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("case"), std::string::npos) << error.what();
  }
}

// The reader also accepts fixed-length string attributes, as other tools often write them.
TEST_F(ResultsFileTest, ReaderAcceptsFixedLengthStringAttributes) {
  const fs::path file = directory_ / "fixed.h5";
  write_results_file(results_to_write(), sample_metadata(), file);

  const hid_t handle = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(handle, 0);
  ASSERT_GE(H5Adelete(handle, "case"), 0);
  const std::string value = "renamed_case";
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 4);
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(handle, "case", type, space, H5P_DEFAULT, H5P_DEFAULT);
  std::string padded = value + std::string(4, '\0');
  ASSERT_GE(H5Awrite(attribute, type, padded.data()), 0);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(handle);

  EXPECT_EQ(read_results_file(file).case_name, "renamed_case");
}

TEST_F(ResultsFileTest, KinematicsGoToTablesAViewerReads) {
  Results written = results_to_write();
  written.kinematics.segments = {"PEND", "BOB"};
  written.kinematics.ellipsoids = {{1, {0.1, 0.1, 0.2}, {0, 0, 0.05}, {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  written.kinematics.planes = {"floor"};
  written.kinematics.plane_corners = {{0, 0, 1, 1, 0, 1, 0, 1, 1}};
  written.kinematics.belts = {"lap"};
  written.kinematics.airbags = {"bag"};
  for (int f = 0; f < 3; ++f) {
    KinematicFrame frame;
    frame.time = 0.001 * f;
    frame.positions = {{0, 0, 0}, {0.1 * f, 0, 0.5}};
    frame.attitudes = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    frame.belts = {std::vector<std::array<double, 3>>(f == 1 ? 2 : 3, {0.0, 0.0, 0.0})};
    frame.airbags = {{-1, {0.1 * f, 0.1 * f, 0.1 * f}, {0.5, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
    written.kinematics.frames.push_back(frame);
  }
  const fs::path file = directory_ / "kinematics.h5";
  write_results_file(written, sample_metadata(), file);
  const hid_t handle = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(handle, 0);
  auto dimensions = [&](const std::string& name) {
    const hid_t dataset = H5Dopen2(handle, name.c_str(), H5P_DEFAULT);
    EXPECT_GE(dataset, 0) << name;
    const hid_t space = H5Dget_space(dataset);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
    H5Sclose(space);
    H5Dclose(dataset);
    return std::vector<hsize_t>(dims, dims + rank);
  };
  EXPECT_EQ(dimensions("/kinematics/time"), (std::vector<hsize_t>{3, 1}));
  EXPECT_EQ(dimensions("/kinematics/segment_positions"), (std::vector<hsize_t>{3, 6}));
  EXPECT_EQ(dimensions("/kinematics/segment_attitudes"), (std::vector<hsize_t>{3, 18}));
  EXPECT_EQ(dimensions("/kinematics/ellipsoids"), (std::vector<hsize_t>{1, 16}));
  EXPECT_EQ(dimensions("/kinematics/plane_corners"), (std::vector<hsize_t>{1, 9}));
  EXPECT_EQ(dimensions("/kinematics/belt_lap"), (std::vector<hsize_t>{3, 9})) << "the most vertices in play, NaN past them";
  EXPECT_EQ(dimensions("/kinematics/airbag_bag"), (std::vector<hsize_t>{3, 15})) << "centre, axes, semi-axes";
  std::vector<double> positions(18);
  const hid_t dataset = H5Dopen2(handle, "/kinematics/segment_positions", H5P_DEFAULT);
  ASSERT_GE(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, positions.data()), 0);
  H5Dclose(dataset);
  H5Fclose(handle);
  EXPECT_DOUBLE_EQ(positions[2 * 6 + 3], 0.2) << "frame 2, BOB's x";
  // The channels and scalars read back as before.
  expect_same_results(written, read_results_file(file));
}

} // namespace
} // namespace cvs
