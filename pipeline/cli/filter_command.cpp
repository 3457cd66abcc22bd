// `cvs filter`: every channel of a CSV through the SAE J211 CFC filter of the given class.
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/signal/cfc_filter.hpp"

#include <cmath>
#include <iostream>

namespace cvs {

namespace {

int filter_command(const std::vector<std::string>& arguments) {
  if (arguments.size() != 4 || arguments[0] != "--cfc") return usage_error();
  const double cfc = std::stod(arguments[1]);
  MeasuredDataset dataset = read_measured_csv(arguments[2]);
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

const Subcommand filter_subcommand{"filter", R"(  cvs filter --cfc N IN.csv OUT.csv     SAE J211 CFC N filter of every channel of a CSV
)", filter_command};

} // namespace cvs
