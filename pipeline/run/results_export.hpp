// Results leaving for a lab's own tools (DIAdem, HyperGraph, pyisomme, a spreadsheet): a run's
// channels as a measured test, each with its ISO/TS 13499 code where the committed mapping
// (cases/models/iso_13499_channel_codes.json, or another file of the same form) names one, then
// written as an ISO-MME 1.6 test folder or a CSV (`cvs export`). Values stay in the units the
// results hold them in; the times are the run's output samples.
#pragma once

#include "core/results.hpp"
#include "pipeline/measured/measured_channel.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace cvs {

// Channel name -> 16-character code.
using ChannelCodes = std::map<std::string, std::string>;

// The mapping's "codes". Throws CaseError naming the file and the JSON pointer of an entry that is
// not a 16-character code of upper-case letters and digits.
ChannelCodes read_channel_codes(const std::filesystem::path& file);

// The run's channels as a test named after its case; `source` names the results file in each
// channel's source ("<source> <channel>").
MeasuredDataset results_as_dataset(const Results& results, const std::string& source, const ChannelCodes& codes = {});

} // namespace cvs
