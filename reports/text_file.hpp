// Writing a whole text file in place: a page into its staging directory, gnuplot's data and script.
#pragma once

#include <filesystem>
#include <string>

namespace cvs {

// Writes `text` to `file` (truncated). Throws std::runtime_error "<context>: cannot write <file>".
void write_text_file(const std::filesystem::path& file, const std::string& text, const std::string& context);

} // namespace cvs
