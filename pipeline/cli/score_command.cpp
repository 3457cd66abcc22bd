// `cvs score`: two curves rated against each other (ISO/TS 18571 and the field's other metrics).
#include "pipeline/cli/first_curve.hpp"
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/metrics/curve_score.hpp"

#include <cstdio>
#include <iostream>

namespace cvs {

namespace {

int score_command(const std::vector<std::string>& given) {
  std::vector<std::string> arguments = given;
  const CsvReadOptions csv = take_csv_flags(arguments);
  if (arguments.size() < 2) return usage_error();
  const bool json = arguments.size() > 2 && arguments[2] == "--json";
  const FirstCurve test = read_first_curve(arguments[0], csv);
  FirstCurve cae = read_first_curve(arguments[1], csv);
  if (test.known && cae.known && test.known->dimension != cae.known->dimension) {
    std::cerr << "cvs score: the curves' units do not measure the same quantity (" << test.unit << ", " << cae.unit << ")\n";
    return 1;
  }
  // The CAE curve in the test's unit.
  for (double& value : cae.curve.values) value *= cae.si_per_unit / test.si_per_unit;
  const CurveScore score = score_curves(test.curve, cae.curve);
  if (json) {
    std::cout << to_json(score).dump(2) << "\n";
    return 0;
  }
  const auto& iso = score.iso18571;
  std::printf("ISO/TS 18571 over %.4f..%.4f s (%zu samples at 10 kHz)\n", score.start, score.end, score.samples);
  std::printf("  corridor Z %.3f  phase EP %.3f (shift %d samples)  magnitude EM %.3f  slope ES %.3f\n", iso.corridor,
              iso.phase, iso.phase_shift_samples, iso.magnitude, iso.slope);
  std::printf("  overall R %.3f  grade %s\n", iso.overall, iso.grade.c_str());
  std::printf("peak error %.2f %%, time of peak error %.2f ms\n", 100.0 * score.peak_error, 1000.0 * score.time_of_peak_error);
  std::printf("Sprague & Geers M %.3f P %.3f C %.3f, NRMSE %.3f\n", score.sprague_geers.magnitude, score.sprague_geers.phase,
              score.sprague_geers.comprehensive, score.normalized_rms_error);
  return 0;
}

} // namespace

const Subcommand score_subcommand{"score", R"(  cvs score TEST CAE [--json] [--unit NAME=UNIT] [--separator ;|,|tab] [--decimal ,|.]
                                        ISO/TS 18571 ratings (corridor, phase, magnitude, slope,
                                        overall, grade), peak and timing errors, Sprague & Geers and
                                        NRMSE of two curves on a common 10 kHz base over their
                                        shared time range; a curve is a CSV (its first value
                                        column), an ISO-MME folder or a results file .h5, with
                                        :CHANNEL (ISO code, name or number), e.g.
                                        LAB_DIR:11HEAD0000H3ACXA out/results/run.h5:head.accel.x
)", score_command};

} // namespace cvs
