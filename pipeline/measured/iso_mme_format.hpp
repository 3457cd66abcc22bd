// What the ISO-MME 1.6 reader and writer share: the header keys of a channel file, the NOVALUE
// marker, the key padding and the three-digit channel file numbers.
#pragma once

#include "pipeline/measured/measured_text.hpp"

#include <cctype>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>

namespace cvs::iso_mme_format {

namespace fs = std::filesystem;

inline constexpr std::string_view no_value = "NOVALUE";
inline constexpr std::size_t key_width = 28; // keys are padded to this many characters before the ':'
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Header keys of a channel file that the reader interprets and the writer regenerates.
namespace key {
inline constexpr const char* code = "Channel code";
inline constexpr const char* name = "Name of the channel";
inline constexpr const char* unit = "Unit";
inline constexpr const char* sampling_interval = "Sampling interval";
inline constexpr const char* first_time = "Time of first sample";
inline constexpr const char* samples = "Number of samples";
inline constexpr const char* reference = "Reference channel";
inline constexpr const char* reference_name = "Reference channel name";
inline constexpr const char* frequency_class = "Channel frequency class";
inline constexpr const char* data_source = "Data source";
inline constexpr const char* data_status = "Data status";
inline constexpr const char* maximum = "First global maximum value";
inline constexpr const char* maximum_time = "Time of maximum value";
inline constexpr const char* minimum = "First global minimum value";
inline constexpr const char* minimum_time = "Time of minimum value";
inline constexpr const char* edition = "Data format edition number";
inline constexpr const char* instrumentation = "Instrumentation standard";
inline constexpr const char* channel_count = "Number of channels";
inline constexpr const char* channel_entry_prefix = "Name of channel ";
} // namespace key

inline bool is_no_value(std::string_view value) { return trim_blanks(value) == no_value; }

inline std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// How a channel file gives its time.
enum class TimeBase { implicit, explicit_reference, own_values };

// A channel file's number as its extension: 1 -> "001".
inline std::string three_digits(std::size_t number) {
  std::string text = std::to_string(number);
  return std::string(text.size() < 3 ? 3 - text.size() : 0, '0') + text;
}

} // namespace cvs::iso_mme_format
