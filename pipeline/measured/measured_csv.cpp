#include "pipeline/measured/measured_csv.hpp"

#include "pipeline/files/atomic_file.hpp"

#include "pipeline/measured/measured_data_error.hpp"
#include "pipeline/measured/measured_text.hpp"
#include "pipeline/signal/signal.hpp"
#include "pipeline/units/measured_units.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <set>
#include <stdexcept>

namespace cvs {

namespace {

namespace fs = std::filesystem;

constexpr double missing_value = std::numeric_limits<double>::quiet_NaN();

// The cells of a line, split at every separator, blanks trimmed.
std::vector<std::string> split_cells(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(separator, start);
    cells.emplace_back(trim_blanks(std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

bool is_comment_or_blank(const std::string& line) {
  const std::string_view text = trim_blanks(line);
  return text.empty() || text.front() == '#';
}

// A header cell: a name and its unit.
struct ColumnHeader {
  std::string name;
  std::string unit_text;
  MeasuredUnit unit;
};

std::string column_field(std::size_t column, const std::string& cell) {
  return "column " + std::to_string(column) + " \"" + cell + "\"";
}

// "<name> [<unit>]", "<name> (<unit>)", "<name>_<unit>" (a unit the project knows after the last
// underscore), or a bare name whose unit `units` gives.
ColumnHeader parse_header_cell(const fs::path& file, std::size_t line, std::size_t column, const std::string& cell,
                               const std::map<std::string, std::string>& units) {
  const std::string field = column_field(column, cell);
  ColumnHeader header;
  for (const auto& [open_mark, close_mark] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const auto open = cell.rfind(open_mark);
    if (cell.empty() || cell.back() != close_mark || open == std::string::npos) continue;
    header.name = std::string(trim_blanks(std::string_view(cell).substr(0, open)));
    header.unit_text = std::string(trim_blanks(std::string_view(cell).substr(open + 1, cell.size() - open - 2)));
    if (header.unit_text.empty()) throw MeasuredDataError(file, line, field, std::string("missing unit in the ") + (open_mark == '[' ? "brackets" : "parentheses"));
    break;
  }
  if (header.unit_text.empty()) {
    header.name = cell;
    if (const auto underscore = cell.rfind('_'); underscore != std::string::npos && underscore > 0 &&
                                                  find_measured_unit(cell.substr(underscore + 1))) {
      header.name = cell.substr(0, underscore);
      header.unit_text = cell.substr(underscore + 1);
    }
  }
  if (header.name.empty()) throw MeasuredDataError(file, line, field, "missing name before the unit");
  if (header.unit_text.empty()) {
    const auto given = units.find(header.name);
    if (given == units.end())
      throw MeasuredDataError(file, line, field,
                              "no unit: write it \"" + header.name + " [<unit>]\", \"" + header.name + " (<unit>)\" or \"" + header.name +
                                  "_<unit>\", or give it (--unit " + header.name + "=<unit>)");
    header.unit_text = given->second;
  }
  const auto unit = find_measured_unit(header.unit_text);
  if (!unit)
    throw MeasuredDataError(file, line, field, "unknown unit \"" + header.unit_text + "\" (" + known_measured_units_text() + ")");
  header.unit = *unit;
  return header;
}

// The header line's separator: a tab or a semicolon when the line holds one and no comma, else a comma.
char detected_separator(const std::string& header) {
  if (header.find(',') != std::string::npos) return ',';
  if (header.find(';') != std::string::npos) return ';';
  if (header.find('\t') != std::string::npos) return '\t';
  return ',';
}

// A cell's number with `decimal` as its decimal mark ("1,25" in a European export).
std::optional<double> parse_cell_number(const std::string& cell, char decimal) {
  if (decimal == '.') return parse_decimal(cell);
  if (cell.find('.') != std::string::npos) return std::nullopt;
  std::string text = cell;
  std::replace(text.begin(), text.end(), decimal, '.');
  return parse_decimal(text);
}

// True for a 16-character ISO-MME channel code (upper-case letters and digits).
bool looks_like_iso_code(const std::string& name) {
  return name.size() == 16 && std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
         });
}

bool is_missing_cell(const std::string& cell) { return cell.empty() || cell == "NaN" || cell == "nan" || cell == "NAN"; }

void require_writable(const std::string& what, const std::string& text) {
  if (text.empty() || text.find_first_of(",[]\r\n") != std::string::npos || text.front() == '#')
    throw std::invalid_argument("CSV " + what + " \"" + text + "\" is empty or holds a comma, a bracket or a line break");
}

// Comment lines, one per line of `text`.
void append_comment(std::string& out, const std::string& text) {
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find_first_of("\r\n", start);
    out += "# " + text.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
    if (end == std::string::npos) return;
    start = end + 1;
  }
}

} // namespace

MeasuredDataset read_measured_csv(const std::filesystem::path& file, const CsvReadOptions& options) {
  const DecodedText decoded = read_text_decoded(file);
  const std::vector<std::string> lines = split_lines(decoded.text);
  std::size_t index = 0;
  while (index < lines.size() && is_comment_or_blank(lines[index])) ++index;
  if (index == lines.size()) throw MeasuredDataError(file, lines.size() + 1, "header", "missing header row \"time [s],<channel> [<unit>],...\"");

  const std::size_t header_line = index + 1;
  const char separator = options.separator != 0 ? options.separator : detected_separator(lines[index]);
  // A semicolon-separated file is a European export: its decimal mark is a comma.
  const char decimal = options.decimal != 0 ? options.decimal : separator == ';' ? ',' : '.';
  if (decimal == separator) throw MeasuredDataError(file, header_line, "header", "the decimal mark and the separator are both '" + std::string(1, separator) + "'");
  const std::vector<std::string> cells = split_cells(lines[index], separator);
  std::vector<ColumnHeader> columns;
  for (std::size_t k = 0; k < cells.size(); ++k) columns.push_back(parse_header_cell(file, header_line, k + 1, cells[k], options.units));
  std::string first_name = columns.front().name;
  std::transform(first_name.begin(), first_name.end(), first_name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (first_name != "time" || columns.front().unit.dimension != Dimension::time)
    throw MeasuredDataError(file, header_line, column_field(1, cells.front()),
                            "expected the time column first: \"time [s]\", \"time (ms)\", \"time_s\", ...");
  if (columns.size() < 2) throw MeasuredDataError(file, header_line, "header", "expected at least one channel column after time");
  std::set<std::string> names;
  for (std::size_t k = 1; k < columns.size(); ++k)
    if (!names.insert(columns[k].name).second)
      throw MeasuredDataError(file, header_line, column_field(k + 1, cells[k]), "duplicate channel name");

  MeasuredDataset dataset;
  dataset.text_encoding = decoded.encoding;
  dataset.test_name = file.stem().string();
  std::vector<double> time;
  std::vector<std::vector<double>> values(columns.size() - 1);
  for (++index; index < lines.size(); ++index) {
    if (is_comment_or_blank(lines[index])) continue;
    const std::size_t line = index + 1;
    const std::vector<std::string> row = split_cells(lines[index], separator);
    if (row.size() != columns.size())
      throw MeasuredDataError(file, line, "row",
                              "expected " + std::to_string(columns.size()) + " cells, got " + std::to_string(row.size()));
    const auto t = parse_cell_number(row.front(), decimal);
    if (!t || !std::isfinite(*t)) throw MeasuredDataError(file, line, column_field(1, cells.front()), "expected a number, got \"" + row.front() + "\"");
    const double seconds = *t * columns.front().unit.si_per_unit;
    if (!time.empty() && !(seconds > time.back()))
      throw MeasuredDataError(file, line, column_field(1, cells.front()),
                              "time must increase (" + row.front() + " follows " + format_decimal(time.back() / columns.front().unit.si_per_unit) + ")");
    time.push_back(seconds);
    for (std::size_t k = 1; k < row.size(); ++k) {
      if (is_missing_cell(row[k])) {
        values[k - 1].push_back(missing_value);
        continue;
      }
      const auto value = parse_cell_number(row[k], decimal);
      if (!value) throw MeasuredDataError(file, line, column_field(k + 1, cells[k]), "expected a number, got \"" + row[k] + "\"");
      values[k - 1].push_back(*value);
    }
  }

  // A uniform time (to a millionth of a step) gives the channels a sampling interval.
  const double interval = uniform_interval(time).value_or(missing_value);
  for (std::size_t k = 1; k < columns.size(); ++k) {
    MeasuredChannel channel;
    channel.name = columns[k].name;
    if (looks_like_iso_code(channel.name)) channel.iso_code = channel.name;
    channel.unit = columns[k].unit.name;
    channel.sampling_interval = interval;
    channel.first_time = time.empty() ? missing_value : time.front();
    channel.time = time;
    channel.values = std::move(values[k - 1]);
    channel.filter_class = "unknown";
    channel.source = file.string() + " column " + std::to_string(k + 1);
    channel.text_encoding = decoded.encoding;
    channel.attributes["Unit"] = columns[k].unit_text;
    dataset.channels.push_back(std::move(channel));
  }
  return dataset;
}

void write_measured_csv(const MeasuredDataset& dataset, const std::filesystem::path& file) {
  std::vector<double> time = dataset.channels.empty() ? std::vector<double>{} : sample_times(dataset.channels.front());
  double scale = 0.0;
  for (double t : time) scale = std::max(scale, std::abs(t));
  std::string header = "time [s]";
  for (const auto& channel : dataset.channels) {
    require_writable("channel name", channel.name);
    if (!measured_unit_named(channel.unit))
      throw std::invalid_argument("channel \"" + channel.name + "\": unknown unit \"" + channel.unit + "\" (" +
                                  known_measured_units_text() + ")");
    const std::vector<double> times = sample_times(channel);
    if (channel.values.size() != times.size())
      throw std::invalid_argument("channel \"" + channel.name + "\": " + std::to_string(channel.values.size()) +
                                  " values but " + std::to_string(times.size()) + " times");
    bool same = times.size() == time.size();
    for (std::size_t i = 0; same && i < times.size(); ++i) same = std::abs(times[i] - time[i]) <= 1e-9 * scale;
    if (!same)
      throw std::invalid_argument("channel \"" + channel.name + "\" does not share the sample times of \"" +
                                  dataset.channels.front().name + "\" (a CSV holds one time column)");
    header += "," + channel.name + " [" + channel.unit + "]";
  }
  for (std::size_t i = 0; i < time.size(); ++i)
    if (!std::isfinite(time[i]) || (i > 0 && !(time[i] > time[i - 1])))
      throw std::invalid_argument("CSV time must be finite and strictly increasing (sample " + std::to_string(i) + ")");

  std::string text;
  if (!dataset.test_name.empty()) append_comment(text, "test: " + dataset.test_name);
  for (const auto& [name, value] : dataset.attributes) append_comment(text, name + ": " + value);
  text += header + "\n";
  for (std::size_t i = 0; i < time.size(); ++i) {
    text += format_decimal(time[i]);
    for (const auto& channel : dataset.channels) {
      const double value = channel.values[i];
      if (!std::isnan(value) && !std::isfinite(value))
        throw std::invalid_argument("channel \"" + channel.name + "\": sample " + std::to_string(i) + " is not finite");
      text += "," + (std::isnan(value) ? std::string() : format_decimal(value));
    }
    text += "\n";
  }
  write_file_atomically(file, text);
}

} // namespace cvs
