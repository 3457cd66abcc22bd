// The layout's rules of dependency (ARCHITECTURE.md), checked on the source tree: every
// `#include "..."` of a project file names a folder its own folder may depend on, so the data flow
// case → metrics → run → comparison → diagnosis → validation → study runs one way, and nothing outside the
// command line includes the report generator.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The folder a project file belongs to: "core", "pipeline/<stage>", "pipeline" (the headers
// shared by every stage), "reports" or "tests".
std::string folder_of(const std::string& relative) {
  const auto first = relative.find('/');
  if (first == std::string::npos) return relative;
  const std::string top = relative.substr(0, first);
  if (top != "pipeline") return top;
  const auto second = relative.find('/', first + 1);
  return second == std::string::npos ? "pipeline" : relative.substr(0, second);
}

// What each folder may include besides itself and the shared pipeline headers.
const std::map<std::string, std::set<std::string>>& allowed_dependencies() {
  static const std::set<std::string> below_case{"core", "pipeline/units", "pipeline/json", "pipeline/files",
                                                "pipeline/ranks", "pipeline/signal", "pipeline/measured"};
  static const std::map<std::string, std::set<std::string>> rules = [] {
    std::map<std::string, std::set<std::string>> r;
    r["core"] = {};
    r["pipeline/units"] = {"core"};
    r["pipeline/files"] = {};
    r["pipeline/ranks"] = {};
    r["pipeline/signal"] = {};
    // Legacy decks made cases: text to JSON, beside the engine's rotations and results.
    r["pipeline/deck"] = {"core"};
    r["pipeline/json"] = {"core", "pipeline/units"};
    r["pipeline/measured"] = {"core", "pipeline/units", "pipeline/json", "pipeline/files", "pipeline/signal"};
    r["pipeline/case"] = below_case;
    r["pipeline/metrics"] = below_case;
    r["pipeline/metrics"].insert("pipeline/case");
    // A case's scalars include injury criteria (HIC, severity index), computed as the run ends.
    r["pipeline/run"] = r["pipeline/metrics"];
    r["pipeline/run"].insert("pipeline/metrics");
    r["pipeline/comparison"] = r["pipeline/run"];
    r["pipeline/comparison"].insert("pipeline/run");
    r["pipeline/diagnosis"] = r["pipeline/comparison"];
    r["pipeline/diagnosis"].insert("pipeline/comparison");
    r["pipeline/validation"] = r["pipeline/diagnosis"];
    r["pipeline/validation"].insert("pipeline/diagnosis");
    r["pipeline/study"] = r["pipeline/validation"];
    r["pipeline/study"].insert("pipeline/validation");
    r["reports"] = r["pipeline/study"];
    r["reports"].insert("pipeline/study");
    r["pipeline/cli"] = r["reports"];
    r["pipeline/cli"].insert("reports");
    r["pipeline/cli"].insert("pipeline/deck");
    return r;
  }();
  return rules;
}

struct Violation {
  std::string file, included;
};

std::vector<Violation> violations_in(const fs::path& root) {
  const std::regex include_line(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<Violation> found;
  for (const char* top : {"core", "pipeline", "reports"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const auto extension = entry.path().extension();
      if (!entry.is_regular_file() || (extension != ".cpp" && extension != ".hpp")) continue;
      const std::string relative = fs::relative(entry.path(), root).generic_string();
      const std::string from = folder_of(relative);
      const auto rule = allowed_dependencies().find(from);
      std::ifstream in(entry.path());
      std::smatch match;
      for (std::string line; std::getline(in, line);) {
        if (!std::regex_search(line, match, include_line)) continue;
        const std::string included = match[1];
        const std::string to = folder_of(included);
        if (to == from || (to == "pipeline" && from != "core")) continue;
        if (rule == allowed_dependencies().end() || !rule->second.count(to)) found.push_back({relative, included});
      }
    }
  }
  return found;
}

TEST(DependencyRules, EveryIncludeRunsDownTheDataFlow) {
  const auto violations = violations_in(CVS_SOURCE_DIR);
  for (const auto& v : violations) ADD_FAILURE() << v.file << " includes " << v.included;
  EXPECT_TRUE(violations.empty());
}

TEST(DependencyRules, EveryPipelineFolderHasARule) {
  for (const auto& entry : fs::directory_iterator(fs::path(CVS_SOURCE_DIR) / "pipeline")) {
    if (!entry.is_directory()) continue;
    const std::string folder = "pipeline/" + entry.path().filename().string();
    EXPECT_TRUE(allowed_dependencies().count(folder)) << folder << " has no rule of dependency";
  }
}

TEST(DependencyRules, PipelineTopLevelHoldsOnlySharedHeaders) {
  for (const auto& entry : fs::directory_iterator(fs::path(CVS_SOURCE_DIR) / "pipeline"))
    if (entry.is_regular_file()) {
      EXPECT_EQ(entry.path().extension(), ".hpp") << entry.path().filename();
    }
}

TEST(DependencyRules, AnIncludeAgainstTheFlowIsFound) {
  // A scratch tree where the signal stage includes the diagnosis: the check must report it.
  const fs::path root = fs::temp_directory_path() / "cvs_dependency_rules_test";
  fs::remove_all(root);
  fs::create_directories(root / "core");
  fs::create_directories(root / "reports");
  fs::create_directories(root / "pipeline" / "signal");
  std::ofstream(root / "pipeline" / "signal" / "bad.cpp") << "#include \"pipeline/diagnosis/diagnose.hpp\"\n";
  std::ofstream(root / "pipeline" / "signal" / "good.cpp") << "#include \"pipeline/signal/signal.hpp\"\n";
  const auto violations = violations_in(root);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_EQ(violations[0].file, "pipeline/signal/bad.cpp");
  fs::remove_all(root);
}

} // namespace
