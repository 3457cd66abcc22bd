// Reading and writing ISO-MME 1.6 test folders (ISO/TS 13499):
//
//   <dir>/<test>.mme           test-level fields ("Key<padded to 28>:value" lines)
//   <dir>/Channel/<test>.chn   "Instrumentation standard", "Number of channels",
//                              "Name of channel 001" : "<16-character code> / <name>", ...
//   <dir>/Channel/<test>.001   a channel: header fields, then one value per line (NOVALUE = missing)
//
// Time is implicit (t_i = "Time of first sample" + i * "Sampling interval", i = 0 .. n-1) or explicit:
// "Reference channel" explicit with "Reference channel name" naming (by code, else by name) a
// channel of the same test whose values are the times. A channel with a time unit and neither a
// reference nor a sampling interval is a time channel: its own values are its times.
//
// Files are UTF-8 (with or without a BOM), else Windows-1252, else ISO-8859-1 (converted to UTF-8;
// MeasuredChannel::text_encoding and MeasuredDataset::text_encoding say which). Unit spellings are normalised to the
// project's names (pipeline/measured_units.hpp); values are not rescaled. Every header field of a
// channel, as read, is kept in MeasuredChannel::attributes (so "Unit" keeps the original spelling),
// and every .mme field (plus the .chn's "Instrumentation standard") in MeasuredDataset::attributes.
#pragma once

#include "pipeline/measured/measured_channel.hpp"

#include <filesystem>

namespace cvs {

// Reads the test folder `directory` (exactly one <test>.mme in it). Malformed files raise
// MeasuredDataError (a std::runtime_error) "<file>:<line>: <field>: <what>": a missing mandatory
// key, a "Number of samples" that does not match the values, a non-numeric value, an unknown unit,
// an explicit time reference that names no channel. A channel's `time` is always filled.
MeasuredDataset read_iso_mme(const std::filesystem::path& directory);

// Writes `dataset` as the test folder `directory`, replacing it as a whole: everything is written
// into a temporary sibling folder first, which is then renamed into place. A channel is written
// with implicit time when its times are uniform, else explicit, referring to a time channel of the
// dataset with the same times or to a generated one ("Time reference 1", ...) appended at the end.
// Throws std::invalid_argument for a dataset that cannot be written (no test name, unknown unit,
// values and times of different lengths), std::runtime_error naming the path on I/O failure.
void write_iso_mme(const MeasuredDataset& dataset, const std::filesystem::path& directory);

} // namespace cvs
