// Files that appear whole or not at all: written beside their destination under a unique hidden
// name, then renamed over it (rename(2) is atomic within one file system).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace cvs {

// A unique hidden name for a temporary file or directory beside `destination`:
// <parent>/.<file name>.<pid>-<counter>.tmp
std::filesystem::path temporary_sibling(const std::filesystem::path& destination);

// Writes `content` to a temporary sibling of `file`, then renames it over `file`. The parent
// directory must exist. Throws std::runtime_error (the temporary file removed) when writing fails.
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

// A fresh directory (mkdtemp) named <parent>/<prefix>XXXXXX; removed with its contents on
// destruction unless keep() was called. Throws std::runtime_error when it cannot be created.
class TemporaryDirectory {
public:
  TemporaryDirectory(const std::filesystem::path& parent, const std::string& prefix);
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  void keep() { keep_ = true; }

private:
  std::filesystem::path path_;
  bool keep_ = false;
};

} // namespace cvs
