#include "pipeline/cli/first_curve.hpp"

#include "pipeline/metrics/curve_score.hpp"
#include "pipeline/run/curve_source.hpp"

#include <stdexcept>

namespace cvs {

FirstCurve read_first_curve(const std::string& source, const CsvReadOptions& options) {
  const MeasuredDataset dataset = read_curve_source(source, options);
  if (dataset.channels.empty()) throw std::runtime_error(source + ": no value column");
  if (dataset.channels.size() > 1 && parse_curve_source(source).kind != CurveSource::Kind::csv)
    throw std::runtime_error(source + ": " + std::to_string(dataset.channels.size()) +
                             " channels: name one, " + source + ":<ISO code, name or number>");
  const MeasuredChannel& channel = dataset.channels.front();
  FirstCurve first;
  first.unit = channel.unit;
  first.known = find_measured_unit(channel.unit);
  first.si_per_unit = first.known ? first.known->si_per_unit : 1.0;
  first.curve = signal_of(channel);
  return first;
}

CsvReadOptions take_csv_flags(std::vector<std::string>& arguments) {
  CsvReadOptions options;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (argument != "--unit" && argument != "--separator" && argument != "--decimal") {
      rest.push_back(argument);
      continue;
    }
    if (i + 1 >= arguments.size()) throw std::invalid_argument(argument + " needs a value");
    const std::string value = arguments[++i];
    if (argument == "--unit") {
      const auto equals = value.find('=');
      if (equals == std::string::npos || equals == 0 || equals + 1 == value.size())
        throw std::invalid_argument("--unit takes NAME=UNIT, not " + value);
      options.units[value.substr(0, equals)] = value.substr(equals + 1);
    } else if (argument == "--separator") {
      if (value != ";" && value != "," && value != "tab") throw std::invalid_argument("--separator takes ';', ',' or tab, not " + value);
      options.separator = value == "tab" ? '\t' : value[0];
    } else {
      if (value != "," && value != ".") throw std::invalid_argument("--decimal takes ',' or '.', not " + value);
      options.decimal = value[0];
    }
  }
  arguments = std::move(rest);
  return options;
}

} // namespace cvs
