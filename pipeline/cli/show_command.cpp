// `cvs show`: a results file summarised (scalars, channels' ranges and extremes, solver
// statistics, messages), some of its channels printed as CSV, or its first sample in the layout of
// CVS-IV's time-zero printout.
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/run/results_file.hpp"
#include "reports/time_zero_printout.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace cvs {

namespace {

// The channels named after --csv, time first, one row per sample.
int print_channels_as_csv(const std::vector<std::string>& arguments, const Results& results) {
  std::vector<const Channel*> channels;
  for (std::size_t i = 2; i < arguments.size(); ++i) {
    const Channel* channel = results.find_channel(arguments[i]);
    if (!channel) {
      std::cerr << "cvs show: " << arguments[0] << ": no channel " << arguments[i] << "\n";
      return 1;
    }
    channels.push_back(channel);
  }
  std::printf("time [s]");
  for (const auto* channel : channels) std::printf(",%s [%s]", channel->name.c_str(), channel->unit.c_str());
  std::printf("\n");
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    std::printf("%.9g", results.time[k]);
    for (const auto* channel : channels) std::printf(",%.9g", channel->values[k]);
    std::printf("\n");
  }
  return 0;
}

int show_command(const std::vector<std::string>& arguments) {
  if (arguments.empty()) return usage_error();
  ResultsMetadata metadata;
  const Results results = read_results_file(arguments[0], &metadata);
  if (arguments.size() > 1 && arguments[1] == "--csv") return print_channels_as_csv(arguments, results);
  if (arguments.size() > 1 && arguments[1] == "--time-zero") {
    std::printf("%s", time_zero_printout(results).c_str());
    return 0;
  }
  std::printf("case %s, code %s, created %s\n", metadata.case_name.c_str(), metadata.code_version.c_str(),
              metadata.created_utc.c_str());
  // A quasi-static run counts equilibria and KINSOL's Newton iterations in the same fields.
  if (results.solver.method == "quasi_static")
    std::printf("solver quasi_static: %ld equilibria, %ld Newton iterations, %.3f s\n", results.solver.steps,
                results.solver.rhs_evaluations, results.solver.wall_seconds);
  else
    std::printf("solver %s: %ld steps, %ld right-hand sides, %ld events, %.3f s\n", results.solver.method.c_str(),
                results.solver.steps, results.solver.rhs_evaluations, results.solver.events, results.solver.wall_seconds);
  if (!results.solver.stopped_early.empty()) std::printf("STOPPED EARLY: %s\n", results.solver.stopped_early.c_str());
  for (const auto& scalar : results.scalars)
    std::printf("scalar  %-40s %14.6g %s\n", scalar.name.c_str(), scalar.value, scalar.unit.c_str());
  for (const auto& channel : results.channels) {
    if (channel.values.empty()) continue;
    const auto [low, high] = std::minmax_element(channel.values.begin(), channel.values.end());
    std::printf("channel %-40s min %12.5g at %8.4f s   max %12.5g at %8.4f s  [%s]\n", channel.name.c_str(), *low,
                results.time[low - channel.values.begin()], *high, results.time[high - channel.values.begin()],
                channel.unit.c_str());
  }
  for (const auto& message : results.messages) std::printf("message %s\n", message.c_str());
  return 0;
}

} // namespace

const Subcommand show_subcommand{"show", R"(  cvs show FILE.h5 [--csv CHANNEL...]   summarise a results file (scalars, channels with their
                                        range and the time of their extremes, solver statistics,
                                        messages), or print channels as CSV (time first)
  cvs show FILE.h5 --time-zero          the first sample in the layout of CVS-IV's time-zero
                                        printout (MAIN3D; the channels of an imported deck's case)
)", show_command};

} // namespace cvs
