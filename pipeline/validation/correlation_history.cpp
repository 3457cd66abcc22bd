#include "pipeline/validation/correlation_history.hpp"

#include "pipeline/files/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace cvs {

namespace {

const char* const header =
    "created_utc\tcode_version\tcase\tcase_sha256\teffects\tcomparison\toverall\tcorridor\tphase\tmagnitude\tslope\tgrade"
    "\tpeak_error\ttime_of_peak_error_s";

std::string number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

std::string line_of(const HistoryRow& row) {
  std::ostringstream line;
  line << row.created_utc << '\t' << row.code_version << '\t' << row.case_name << '\t' << row.case_sha256 << '\t'
       << row.effects << '\t' << row.comparison << '\t' << number(row.overall) << '\t' << number(row.corridor) << '\t'
       << number(row.phase) << '\t' << number(row.magnitude) << '\t' << number(row.slope) << '\t' << row.grade << '\t'
       << number(row.peak_error) << '\t' << number(row.time_of_peak_error);
  return line.str();
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, '\t')) fields.push_back(field);
  if (!line.empty() && line.back() == '\t') fields.emplace_back();
  return fields;
}

} // namespace

std::vector<HistoryRow> history_rows(const CaseValidation& validation, const std::string& created_utc) {
  std::vector<HistoryRow> rows;
  HistoryRow base;
  base.created_utc = created_utc;
  base.code_version = validation.code_version;
  base.case_name = validation.case_name;
  base.case_sha256 = validation.case_sha256;
  for (std::size_t i = 0; i < validation.effects.size(); ++i) base.effects += (i ? "," : "") + validation.effects[i];
  for (const auto& curve : validation.curves) {
    if (!curve.error.empty()) continue;
    HistoryRow row = base;
    row.comparison = curve.channel;
    row.overall = curve.score.iso18571.overall;
    row.corridor = curve.score.iso18571.corridor;
    row.phase = curve.score.iso18571.phase;
    row.magnitude = curve.score.iso18571.magnitude;
    row.slope = curve.score.iso18571.slope;
    row.grade = curve.score.iso18571.grade;
    row.peak_error = curve.score.peak_error;
    row.time_of_peak_error = curve.score.time_of_peak_error;
    rows.push_back(row);
  }
  for (const auto& scalar : validation.scalars) {
    if (!scalar.error.empty()) continue;
    HistoryRow row = base;
    row.comparison = "scalar:" + scalar.name;
    row.overall = std::max(0.0, 1.0 - std::abs(scalar.relative_error));
    row.peak_error = scalar.relative_error;
    row.grade = "-";
    rows.push_back(row);
  }
  return rows;
}

std::vector<HistoryRow> read_history(const std::filesystem::path& file) {
  std::vector<HistoryRow> rows;
  std::ifstream in(file);
  if (!in) return rows;
  std::string line;
  int number_of_line = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (line.empty() || line.rfind("created_utc", 0) == 0) continue;
    const auto fields = fields_of(line);
    if (fields.size() != 14)
      throw std::runtime_error(file.string() + ":" + std::to_string(number_of_line) + ": expected 14 tab-separated fields");
    HistoryRow row;
    row.created_utc = fields[0];
    row.code_version = fields[1];
    row.case_name = fields[2];
    row.case_sha256 = fields[3];
    row.effects = fields[4];
    row.comparison = fields[5];
    try {
      row.overall = std::stod(fields[6]);
      row.corridor = std::stod(fields[7]);
      row.phase = std::stod(fields[8]);
      row.magnitude = std::stod(fields[9]);
      row.slope = std::stod(fields[10]);
      row.grade = fields[11];
      row.peak_error = std::stod(fields[12]);
      row.time_of_peak_error = std::stod(fields[13]);
    } catch (const std::exception&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number_of_line) + ": a rating is not a number");
    }
    rows.push_back(row);
  }
  return rows;
}

void append_history(const std::filesystem::path& file, const std::vector<HistoryRow>& rows) {
  std::vector<HistoryRow> all = read_history(file);
  all.insert(all.end(), rows.begin(), rows.end());
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::string text = std::string(header) + '\n';
  for (const auto& row : all) text += line_of(row) + '\n';
  write_file_atomically(file, text);
}

std::vector<RatingDrop> rating_drops(const std::vector<HistoryRow>& history, double threshold) {
  // For each case and comparison: the last row, and the last row of an earlier version of the
  // code or of the case (a model change shows in the case's hash).
  std::map<std::pair<std::string, std::string>, std::vector<const HistoryRow*>> series;
  for (const auto& row : history) series[{row.case_name, row.comparison}].push_back(&row);
  std::vector<RatingDrop> drops;
  for (const auto& [key, rows] : series) {
    const HistoryRow& last = *rows.back();
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
      if ((*it)->code_version == last.code_version && (*it)->case_sha256 == last.case_sha256) continue;
      if ((*it)->overall - last.overall > threshold)
        drops.push_back({key.first, key.second, (*it)->code_version, last.code_version, (*it)->overall, last.overall});
      break;
    }
  }
  return drops;
}

} // namespace cvs
