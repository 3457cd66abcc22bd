// `cvs filter`: every channel of a CSV through the SAE J211 CFC filter of the given class.
#include "pipeline/cli/first_curve.hpp"
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/run/curve_source.hpp"
#include "pipeline/signal/cfc_filter.hpp"

#include <cmath>
#include <iostream>

namespace cvs {

namespace {

int filter_command(const std::vector<std::string>& given) {
  std::vector<std::string> arguments = given;
  const CsvReadOptions csv = take_csv_flags(arguments);
  if (arguments.size() != 4 || arguments[0] != "--cfc") return usage_error();
  const double cfc = std::stod(arguments[1]);
  MeasuredDataset dataset = read_curve_source(arguments[2], csv);
  for (auto& channel : dataset.channels) {
    if (!std::isfinite(channel.sampling_interval)) {
      std::cerr << "cvs filter: " << arguments[2] << ": channel " << channel.name << " is not uniformly sampled\n";
      return 1;
    }
    channel.values = cfc_filter(channel.values, channel.sampling_interval, cfc);
    channel.filter_class = "CFC" + arguments[1];
  }
  write_measured_csv(dataset, arguments[3]);
  return 0;
}

} // namespace

const Subcommand filter_subcommand{"filter", R"(  cvs filter --cfc N IN OUT.csv [--unit NAME=UNIT] [--separator ;|,|tab] [--decimal ,|.]
                                        SAE J211 CFC N filter of every channel of IN (a CSV, an
                                        ISO-MME folder or a results file .h5, or one channel of it:
                                        IN:CHANNEL) into a CSV; channels sharing one time base
)", filter_command};

} // namespace cvs
