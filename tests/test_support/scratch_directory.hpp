// A fresh directory for each test under the system's temporary directory, removed after it.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cvs::test {

// cvs_<suite>_<test>_<process id> under the temporary directory, for the running test (the
// process id keeps runs in parallel apart; '/' of parameterized names becomes '_').
inline std::filesystem::path scratch_directory_of_running_test() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("cvs_") + test->test_suite_name() + "_" + test->name() + "_" + std::to_string(::getpid());
  std::replace(name.begin(), name.end(), '/', '_');
  return std::filesystem::temp_directory_path() / name;
}

// A fixture whose tests each work in `directory_`, created empty before the test and removed after.
class ScratchDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = scratch_directory_of_running_test();
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // Writes `bytes` to `name` under the directory (creating its folders) and returns its path.
  std::filesystem::path write_file(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path file = directory_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << bytes;
    return file;
  }
  // Writes `text` (indented by 2) to `name` under the directory and returns its path.
  std::filesystem::path write_json(const std::string& name, const nlohmann::json& text) const {
    return write_file(name, text.dump(2));
  }
  // Names of the directory's entries (what a writer left there).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(directory_)) names.push_back(entry.path().filename().string());
    return names;
  }

  std::filesystem::path directory_;
};

} // namespace cvs::test
