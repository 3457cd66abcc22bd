// `cvs export`: a results file as an ISO-MME 1.6 test folder or a CSV, its channels carrying ISO/TS
// 13499 codes from the mapping (pipeline/run/results_export).
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/run/results_export.hpp"
#include "pipeline/run/results_file.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace cvs {

namespace {

constexpr const char* default_codes = "cases/models/iso_13499_channel_codes.json";

int export_command(const std::vector<std::string>& arguments) {
  std::string results_file, iso_mme, csv, codes_file;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    const bool takes_value = argument == "--iso-mme" || argument == "--csv" || argument == "--codes";
    if (takes_value && i + 1 >= arguments.size()) return usage_error("cvs export: " + argument + " needs a value");
    if (argument == "--iso-mme") iso_mme = arguments[++i];
    else if (argument == "--csv") csv = arguments[++i];
    else if (argument == "--codes") codes_file = arguments[++i];
    else if (!argument.empty() && argument[0] == '-') return usage_error("cvs export: unknown option " + argument);
    else if (results_file.empty()) results_file = argument;
    else return usage_error("cvs export: one results file only");
  }
  if (results_file.empty() || (iso_mme.empty() && csv.empty())) return usage_error();
  try {
    // The committed mapping when run from the project's folder, else none unless given.
    ChannelCodes codes;
    if (!codes_file.empty()) codes = read_channel_codes(codes_file);
    else if (std::filesystem::exists(default_codes)) codes = read_channel_codes(default_codes);
    const MeasuredDataset dataset = results_as_dataset(read_results_file(results_file), results_file, codes);
    std::size_t coded = 0;
    for (const auto& channel : dataset.channels) coded += channel.iso_code.empty() ? 0 : 1;
    if (!iso_mme.empty()) {
      write_iso_mme(dataset, iso_mme);
      std::printf("wrote %s: %zu channels, %zu with ISO 13499 codes\n", iso_mme.c_str(), dataset.channels.size(), coded);
    }
    if (!csv.empty()) {
      write_measured_csv(dataset, csv);
      std::printf("wrote %s: %zu channels\n", csv.c_str(), dataset.channels.size());
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "cvs export: " << error.what() << "\n";
    return 2;
  }
}

} // namespace

const Subcommand export_subcommand{"export", R"(  cvs export RESULTS.h5 [--iso-mme DIR] [--csv FILE] [--codes FILE]
                                        a run's channels as an ISO-MME 1.6 test folder (a lab's
                                        tools open it) and/or a CSV, in the results' units; each
                                        channel the mapping names carries its ISO/TS 13499 code
                                        (default cases/models/iso_13499_channel_codes.json when run
                                        from the project's folder)
)", export_command};

} // namespace cvs
