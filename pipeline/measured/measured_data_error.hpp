// The error a measured-data text file (ISO-MME, CSV) raises: it names the file, the line (from 1),
// the field and what is wrong, e.g. "m/Channel/t.001:24: Number of samples: header says 20, file has 19".
// Line 0 is about the file or folder as a whole: "m: ISO-MME test folder: no <test>.mme file".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace cvs {

class MeasuredDataError : public std::runtime_error {
 public:
  MeasuredDataError(std::filesystem::path file, std::size_t line, std::string field, std::string message)
      : std::runtime_error(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + field + ": " + message),
        file_(std::move(file)),
        line_(line),
        field_(std::move(field)),
        message_(std::move(message)) {}

  const std::filesystem::path& file() const { return file_; }
  std::size_t line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::filesystem::path file_;
  std::size_t line_;
  std::string field_;
  std::string message_;
};

} // namespace cvs
