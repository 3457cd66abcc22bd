// The one error a case file can raise: it names the file, the JSON pointer of the offending
// value (RFC 6901, "" for the whole document) and what is wrong, e.g.
// "cases/x.json: /joints/3/flexure/stop: expected a number".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace cvs {

class CaseError : public std::runtime_error {
 public:
  CaseError(std::filesystem::path file, std::string pointer, std::string message)
      : std::runtime_error(compose(file, pointer, message)),
        file_(std::move(file)),
        pointer_(std::move(pointer)),
        message_(std::move(message)) {}

  const std::filesystem::path& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& message() const { return message_; }

 private:
  static std::string compose(const std::filesystem::path& file, const std::string& pointer,
                             const std::string& message) {
    if (pointer.empty()) return file.string() + ": " + message;
    return file.string() + ": " + pointer + ": " + message;
  }

  std::filesystem::path file_;
  std::string pointer_;
  std::string message_;
};

} // namespace cvs
