// Crash safety of `cvs validate` (pipeline/files/atomic_file): a validation killed with SIGKILL
// at moments spread over its run leaves every results file whole (readable) or absent, a
// correlation history that parses with no half row, and a report that is the previous one,
// byte for byte, or the new one, whole; the next complete run removes the killed runs'
// temporaries. The runs alternate between two and three cases, so that the old and the new
// report differ in which case pages they hold.
#include "pipeline/run/results_file.hpp"
#include "pipeline/validation/correlation_history.hpp"
#include "reports/html_page.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace cvs {
namespace {

namespace fs = std::filesystem;

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Every regular file under `directory`, by relative path, with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& directory) {
  std::map<std::string, std::string> files;
  if (!fs::is_directory(directory)) return files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(directory))
    if (entry.is_regular_file()) files[entry.path().lexically_relative(directory).generic_string()] = file_text(entry.path());
  return files;
}

// Starts `cvs validate` on `cases`, its output thrown away; returns its process id.
pid_t start_validation(const fs::path& cases, const fs::path& out, const fs::path& history) {
  const std::vector<std::string> words{CVS_BINARY, "validate", "--cases", cases.string(), "--out", out.string(),
                                       "--history", history.string(), "-j", "2"};
  std::vector<char*> arguments;
  for (const std::string& word : words) arguments.push_back(const_cast<char*>(word.c_str()));
  arguments.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = -1;
  const int failed = posix_spawn(&child, CVS_BINARY, &actions, nullptr, arguments.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return failed == 0 ? child : -1;
}

// Runs a validation to its end; returns its wall time, s.
double complete_validation(const fs::path& cases, const fs::path& out, const fs::path& history) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = start_validation(cases, out, history);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status)) << "the complete validation did not exit";
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Whether `report` is one whole report of exactly `case_names`: the index links each case page,
// cases/ holds exactly their pages, every file its manifest lists exists, every page is whole.
testing::AssertionResult whole_report_of(const std::map<std::string, std::string>& report, const std::set<std::string>& case_names) {
  const auto index = report.find("index.html");
  if (index == report.end()) return testing::AssertionFailure() << "no index.html";
  std::set<std::string> pages;
  for (const auto& [path, text] : report) {
    if (path.rfind("cases/", 0) == 0) pages.insert(path);
    if (path.size() > 5 && path.substr(path.size() - 5) == ".html" && text.find("</html>") == std::string::npos)
      return testing::AssertionFailure() << path << " is not whole";
  }
  std::set<std::string> expected;
  for (const std::string& name : case_names) {
    expected.insert("cases/" + name + ".html");
    if (index->second.find(name) == std::string::npos) return testing::AssertionFailure() << "the index does not name " << name;
  }
  if (pages != expected) return testing::AssertionFailure() << "cases/ holds " << pages.size() << " pages, not the run's " << expected.size();
  const auto manifest = report.find(".cvs-report-manifest");
  if (manifest == report.end()) return testing::AssertionFailure() << "no manifest";
  std::istringstream lines(manifest->second);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line.front() != '#' && !report.count(line)) return testing::AssertionFailure() << "missing " << line;
  return testing::AssertionSuccess();
}

// The temporaries under `directory` (hidden .tmp files, hidden .cvs-*-staging folders).
std::vector<std::string> temporaries_under(const fs::path& directory) {
  std::vector<std::string> found;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (name.front() == '.' && (name.find(".tmp") != std::string::npos || name.find("-staging-") != std::string::npos))
      found.push_back(entry.path().string());
  }
  return found;
}

class KilledValidation : public test::ScratchDirectoryTest {};

TEST_F(KilledValidation, LeavesWholeResultsAParsableHistoryAndTheOldOrTheNewReport) {
  // A cases tree of links to committed verification cases, so that their relative paths resolve.
  const fs::path source = CVS_SOURCE_DIR;
  const fs::path cases = directory_ / "cases", out = directory_ / "out", history = directory_ / "history.tsv";
  fs::create_directories(cases / "verification");
  fs::create_directory_symlink(source / "cases" / "models", cases / "models");
  fs::create_directory_symlink(source / "measured", directory_ / "measured");
  const std::vector<std::string> two{"compound_pendulum", "free_chain_energy"};
  const std::string third = "neck_two_joint_oscillation";
  const auto use_cases = [&](bool with_third) {
    std::set<std::string> names(two.begin(), two.end());
    const fs::path link = cases / "verification" / (third + ".json");
    fs::remove(link);
    for (const std::string& name : two)
      if (!fs::exists(fs::symlink_status(cases / "verification" / (name + ".json"))))
        fs::create_symlink(source / "cases" / "verification" / (name + ".json"), cases / "verification" / (name + ".json"));
    if (with_third) {
      fs::create_symlink(source / "cases" / "verification" / (third + ".json"), link);
      names.insert(third);
    }
    return names;
  };

  std::set<std::string> current = use_cases(false);
  complete_validation(cases, out, history);
  // The results are where the kills below look for them (the cases are links to elsewhere).
  for (const std::string& name : two) ASSERT_NO_THROW(read_results_file(out / "results" / "verification" / (name + ".h5"))) << name;
  std::map<std::string, std::string> report = snapshot(out / "report");
  ASSERT_TRUE(whole_report_of(report, current));
  const double run_time = complete_validation(cases, out, history);
  report = snapshot(out / "report");

  const int kills = 8;
  int old_kept = 0, new_found = 0;
  for (int k = 0; k < kills; ++k) {
    const std::set<std::string> next = use_cases(k % 2 == 0);
    const pid_t child = start_validation(cases, out, history);
    ASSERT_GT(child, 0);
    // Moments spread over a run with three cases (which takes about 1.5 of the run measured).
    std::this_thread::sleep_for(std::chrono::duration<double>(1.5 * run_time * (k + 0.5) / kills));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);

    // Results: whole or absent.
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(out / "results"))
      if (entry.is_regular_file() && entry.path().extension() == ".h5" && entry.path().filename().string().front() != '.')
        EXPECT_NO_THROW(read_results_file(entry.path())) << entry.path() << " after kill " << k;
    // History: parses, every line as many fields as the header.
    EXPECT_NO_THROW(read_history(history)) << "after kill " << k;
    std::istringstream lines(file_text(history));
    std::string header;
    std::getline(lines, header);
    const auto fields = std::count(header.begin(), header.end(), '\t');
    for (std::string line; std::getline(lines, line);) EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), fields) << line;
    // Report: the previous one, or the new one whole.
    const std::map<std::string, std::string> after = snapshot(out / "report");
    if (after == report) {
      ++old_kept;
    } else {
      EXPECT_TRUE(whole_report_of(after, next)) << "after kill " << k << " at " << 1.5 * run_time * (k + 0.5) / kills << " s";
      ++new_found;
      report = after;
      current = next;
    }
  }
  // The kills fell both before and after runs had published.
  EXPECT_GT(old_kept, 0);
  // A complete run afterwards removes what the killed ones left.
  current = use_cases(true);
  complete_validation(cases, out, history);
  EXPECT_TRUE(whole_report_of(snapshot(out / "report"), current));
  EXPECT_TRUE(temporaries_under(directory_).empty()) << temporaries_under(directory_).front();
  std::cout << "kills " << kills << ": the old report kept " << old_kept << " times, a new one whole " << new_found
            << " times; a complete run " << run_time << " s\n";
}

} // namespace
} // namespace cvs
