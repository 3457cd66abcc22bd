// Files and folders that appear whole or not at all: written beside their destination under a
// unique hidden name, then renamed over it (rename(2) is atomic within one file system). This is
// the project's one temp-then-rename writer: results, histories, measured data, report pages.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace cvs {

// A unique hidden name for a temporary file or directory beside `destination`:
// <parent>/.<file name>.<pid>-<counter>.tmp
std::filesystem::path temporary_sibling(const std::filesystem::path& destination);

// Calls `write(temporary)` to make a temporary sibling of `file` (a library may write it, such as
// HDF5 or gnuplot), then renames it over `file`. The parent directory must exist. Whatever
// `write` throws propagates, with the temporary removed; a failed rename throws
// std::filesystem::filesystem_error.
void replace_file_atomically(const std::filesystem::path& file,
                             const std::function<void(const std::filesystem::path& temporary)>& write);

// Writes `content` to a temporary sibling of `file`, then renames it over `file`. The parent
// directory must exist. Throws std::runtime_error "<file>: cannot write file (...)" (the temporary
// file removed) when writing fails.
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

// Calls `write(temporary)` to fill a fresh temporary sibling folder of `directory`, then puts it in
// the place of `directory`: an existing folder is exchanged with it in one step (Linux
// renameat2 RENAME_EXCHANGE: a reader sees the old folder or the new, never neither) and then
// removed; where the file system cannot exchange, it is moved aside, the new one renamed in, the
// old one removed (restored if the rename fails). Throws std::runtime_error naming `directory` on
// failure, the temporary removed.
void replace_directory_atomically(const std::filesystem::path& directory,
                                  const std::function<void(const std::filesystem::path& temporary)>& write);

// Swaps two existing paths in one step (renameat2 RENAME_EXCHANGE). False where the file system
// or the kernel cannot, nothing changed.
bool exchange_paths(const std::filesystem::path& a, const std::filesystem::path& b);

// Removes from `directory` the temporaries of processes no longer running (a run killed while it
// wrote): temporary_sibling's .<name>.<pid>-<counter>.tmp and TemporaryDirectory's
// <prefix><pid>-XXXXXX with a hidden prefix. Another live process's temporaries stay.
void remove_stale_temporaries(const std::filesystem::path& directory);

// A fresh directory (mkdtemp) named <parent>/<prefix><pid>-XXXXXX; removed with its contents on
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
