// One input of each fuzzed reader (make fuzz: clang's libFuzzer; the committed corpus and every
// input a fuzzer found are replayed by tests/fuzz/fuzz_regressions_test.cpp). Each returns true
// when the reader accepts the input, false when it refuses it with its own error, the one that
// names the file (CaseError, MeasuredDataError, DeckError); anything else escapes as a finding: another
// exception, a crash, a hang, or a sanitizer's report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace cvs::fuzz {

// The input as a case file, in a scratch copy of the committed cases/ tree so that its includes
// ("../models/part572_50th.json") and merge patches resolve.
bool case_loader(const std::uint8_t* data, std::size_t size);

// The input as an ISO-MME test folder packed into one text: sections, each opened by a line
// "=== <file>" (test.mme, Channel/test.chn, Channel/test.001, ...) and holding that file's lines.
bool iso_mme_reader(const std::uint8_t* data, std::size_t size);

// The input as a curve CSV (pipeline/measured/measured_csv).
bool measured_csv_reader(const std::uint8_t* data, std::size_t size);

// The input as a CVS-IV deck in the printed layout (pipeline/deck/deck_import), refused with
// DeckError.
bool deck_import(const std::uint8_t* data, std::size_t size);

// The folder separator of iso_mme_reader's packed inputs.
inline const std::string iso_mme_section_marker = "=== ";

} // namespace cvs::fuzz
