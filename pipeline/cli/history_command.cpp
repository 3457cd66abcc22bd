// `cvs history`: the correlation history's ratings over versions, filtered by case and channel.
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/validation/correlation_history.hpp"

#include <cstdio>
#include <filesystem>

namespace cvs {

namespace {

int history_command(const std::vector<std::string>& arguments) {
  std::filesystem::path file = "reports/correlation_history.tsv";
  std::string case_filter, channel_filter;
  for (std::size_t i = 0; i + 1 < arguments.size(); i += 2) {
    if (arguments[i] == "--case") case_filter = arguments[i + 1];
    else if (arguments[i] == "--channel") channel_filter = arguments[i + 1];
    else if (arguments[i] == "--history") file = arguments[i + 1];
    else return usage_error();
  }
  std::printf("%-22s %-26s %-40s %-32s %8s %s\n", "created", "code version", "case", "comparison", "rating", "grade");
  for (const auto& row : read_history(file)) {
    if (!case_filter.empty() && row.case_name.find(case_filter) == std::string::npos) continue;
    if (!channel_filter.empty() && row.comparison.find(channel_filter) == std::string::npos) continue;
    std::printf("%-22s %-26s %-40s %-32s %8.3f %s\n", row.created_utc.c_str(), row.code_version.c_str(), row.case_name.c_str(),
                row.comparison.c_str(), row.overall, row.grade.c_str());
  }
  return 0;
}

} // namespace

const Subcommand history_subcommand{"history", R"(  cvs history [--case C] [--channel X] [--history FILE]
                                        the ratings over versions
)", history_command};

} // namespace cvs
