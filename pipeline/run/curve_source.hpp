// Where a command's curves come from (`cvs score`, `filter`, `injury`): a CSV file, an ISO-MME
// test folder or an HDF5 results file, each optionally followed by ":SELECTOR", one channel by
// its ISO 13499 code, its name or its number (the n-th channel from 1: an ISO-MME folder's file
// number .00n, a CSV's n-th value column, a results file's n-th channel):
//   measured/lab_test:11HEAD0000H3ACXA     out/results/run25.h5:head.accel.x     test.csv:2
// A path that exists as written is never split at a colon.
#pragma once

#include "pipeline/measured/measured_channel.hpp"
#include "pipeline/measured/measured_csv.hpp"

#include <filesystem>
#include <string>

namespace cvs {

struct CurveSource {
  std::filesystem::path path;
  std::string selector; // empty: every channel
  enum class Kind { csv, iso_mme, results } kind = Kind::csv;
};

// Throws std::runtime_error naming the text when neither it nor its part before the last colon
// exists.
CurveSource parse_curve_source(const std::string& text);

// The source's channels, or the one its selector names (its text as the channel's source).
// Throws MeasuredDataError or std::runtime_error naming the source, and for a selector that
// matches nothing the channels there are.
MeasuredDataset read_curve_source(const std::string& text, const CsvReadOptions& options = {});

} // namespace cvs
