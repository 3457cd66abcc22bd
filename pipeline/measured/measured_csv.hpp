// Measured curves as CSV: one time column and one column per channel, sharing that time.
//
//   # any comment line (also between rows); blank lines are skipped
//   time [s],head_ax [g],neck_my [N-m]
//   0,0.1,-2
//   0.0001,,-2.5          <- an empty cell (or NaN) is a missing sample
//
// A header cell is "<name> [<unit>]", "<name> (<unit>)" or "<name>_<unit>" (a known unit after
// the last underscore), or a bare name whose unit the reader is given; the first is "time" (any
// case) in s or ms (converted to s), the others any unit of pipeline/measured_units.hpp,
// normalised to the project's name (values are not rescaled). Cells are separated by commas, or
// by semicolons or tabs where the header holds no comma, without quoting; a semicolon-separated
// file (a European export) takes a decimal comma, "0,001;12,5". Time must strictly increase.
// The scalar file format (read_measured_scalars) comes with this header.
#pragma once

#include "pipeline/measured/measured_channel.hpp"
#include "pipeline/measured/measured_scalars.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace cvs {

// Reads a curve CSV; the test name is the file's stem, each channel's source "<file> column <k>",
// its filter class "unknown" and its attributes["Unit"] the unit as spelled in the file.
// A header name that is a 16-character ISO-MME code also becomes the channel's iso_code.
// Errors raise MeasuredDataError (a std::runtime_error) "<file>:<line>: <field>: <what>".
struct CsvReadOptions {
  std::map<std::string, std::string> units; // the unit of a column whose header has none, by its name
  char separator = 0;                       // 0: detected from the header
  char decimal = 0;                         // 0: ',' with a ';' separator, else '.'
};
MeasuredDataset read_measured_csv(const std::filesystem::path& file, const CsvReadOptions& options = {});

// Writes the dataset as a curve CSV through a temporary sibling and a rename: comment lines with
// the test name and attributes, the header, one row per sample (times in s, missing samples empty).
// Throws std::invalid_argument when the channels do not share their sample times or a name or unit
// cannot be written (a comma, a bracket, a line break, an unknown unit).
void write_measured_csv(const MeasuredDataset& dataset, const std::filesystem::path& file);

} // namespace cvs
