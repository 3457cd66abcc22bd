// The curves a diagnosis compares: each measured curve paired with the simulated channel of the
// same name (or the case's "comparisons"), in the simulated channel's unit, on the measured
// samples within the shared window, with the filter class the lab applied. The simulated curve
// is filtered with that class; the measured one is not filtered again (ISO-MME records the class),
// unless a comparison asks for a class the lab did not apply. Units of different dimensions are an error.
#pragma once

#include "core/results.hpp"
#include "pipeline/case/loaded_case.hpp"
#include "pipeline/signal/signal.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cvs {

struct DiagnosisChannel {
  std::string name;            // simulated channel
  std::string unit;            // of the simulated channel; the measured curve is converted to it
  std::string measured_source; // file : channel
  double cfc = 0.0;            // class of the measured data's filter, applied to the simulated curve
  double weight = 1.0;
  Signal measured;             // on its own (uniform) samples within the window
  double scale = 1.0;          // largest |measured|, the normaliser of the residual
};

// Pairs the measured curves with the baseline results. With `measured_directory` (an ISO-MME
// folder) every measured channel named as a simulated one is used; without it, the case's
// comparisons. Throws std::runtime_error when nothing can be compared.
std::vector<DiagnosisChannel> diagnosis_channels(const LoadedCase& loaded, const Results& baseline,
                                                 const std::optional<std::filesystem::path>& measured_directory);

// The simulated curve of a channel on the measured samples, filtered as the measured one was.
// Throws std::runtime_error when the results lack the channel or do not cover the window.
Signal simulated_on_measured_samples(const DiagnosisChannel& channel, const Results& results);

} // namespace cvs
