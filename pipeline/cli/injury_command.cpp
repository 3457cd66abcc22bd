// `cvs injury`: the head injury criteria of a resultant acceleration curve.
#include "pipeline/cli/first_curve.hpp"
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/metrics/injury_summary.hpp"

#include <cstdio>
#include <iostream>

namespace cvs {

namespace {

int injury_command(const std::vector<std::string>& given) {
  std::vector<std::string> arguments = given;
  const CsvReadOptions csv = take_csv_flags(arguments);
  if (arguments.empty()) return usage_error();
  FirstCurve read = read_first_curve(arguments[0], csv);
  Signal& curve = read.curve;
  for (double& value : curve.values) value *= read.si_per_unit / 9.80665; // to g
  const InjurySummary summary = injury_summary(curve);
  if (arguments.size() > 1 && arguments[1] == "--json") {
    std::cout << to_json(summary).dump(2) << "\n";
    return 0;
  }
  std::printf("HIC15 %.1f (t1 %.4f s, t2 %.4f s)\n", summary.hic15.value, summary.hic15.t1, summary.hic15.t2);
  std::printf("HIC36 %.1f (t1 %.4f s, t2 %.4f s)\n", summary.hic36.value, summary.hic36.t1, summary.hic36.t2);
  std::printf("severity index %.1f, 3 ms clip %.2f g (single window %.2f g)\n", summary.severity_index, summary.three_ms_clip,
              summary.three_ms_clip_single);
  return 0;
}

} // namespace

const Subcommand injury_subcommand{"injury", R"(  cvs injury CURVE [--json] [--unit NAME=UNIT] [--separator ;|,|tab] [--decimal ,|.]
                                        HIC15 and HIC36 with t1/t2, severity index (HSI/CSI) and
                                        3 ms clip of a resultant acceleration (g or m/s^2); the
                                        curve as cvs score takes it (CSV, ISO-MME:CHANNEL, .h5:CHANNEL)
)", injury_command};

} // namespace cvs
