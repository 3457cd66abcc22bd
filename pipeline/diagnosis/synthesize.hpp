// Synthetic "measured" data with a hidden effect (`cvs synthesize`): a case is run with the extra
// physical effects of a truth file enabled, a lab's sensor model is applied to the channels the
// truth names, and the curves are written as an ISO-MME test folder. The pipeline later diagnoses
// the effect from that folder alone; nothing written reveals the truth (its file name, effects,
// parameters or sensor errors): only the case, "synthetic", the code version and the filter class.
//
// A truth file:
//
//   {"notes": "why (a string or an array of strings; optional)",
//    "effects": [ ... ],   // optional, may be empty: entries as in a case's "effects"
//                          // (pipeline/effect_loader.hpp), numbers in the CASE file's units
//    "sensor": {"sampling_rate_hz": 10000, "seed": 7,            // pipeline/lab_sensor_model.hpp
//               "channels": {"honeycomb.force": {"noise": 5.0, "offset": 1.0, "cfc": 60}}}}
//
// Any other key is an error. Errors are CaseErrors naming the file and the JSON pointer.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

struct SynthesisResult {
  std::filesystem::path directory;   // the ISO-MME test folder written
  std::vector<std::string> channels; // its channels, in the case's output order
  std::vector<std::string> warnings; // the case's and the run's warnings
};

// Reads the truth, loads the case, enables the truth's effects, simulates, measures every channel
// sensor.channels names (measure_channel with channel_seed(sensor.seed, name)) and writes the test
// folder `out_directory` atomically (write_iso_mme): test name = the case name, channel names and
// units = the simulated ones, implicit time at the lab's sampling rate, "Channel frequency class"
// the lab's CFC or NOVALUE ("none"), "Data source" "synthetic (cvs synthesize of <case file>)".
// Throws CaseError for a bad truth or case (e.g. "truth.json: /sensor/channels/x.y: the case has no
// channel \"x.y\""), std::runtime_error when the run or the write fails.
SynthesisResult synthesize(const std::filesystem::path& case_file, const std::filesystem::path& truth_file,
                           const std::filesystem::path& out_directory);

} // namespace cvs
