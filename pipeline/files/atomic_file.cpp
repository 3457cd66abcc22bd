#include "pipeline/files/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

namespace cvs {

namespace fs = std::filesystem;

fs::path temporary_sibling(const fs::path& destination) {
  static std::atomic<unsigned long> counter{0};
  std::string name = ".";
  name += destination.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  name += ".tmp";
  return destination.parent_path() / name;
}

void replace_file_atomically(const fs::path& file, const std::function<void(const fs::path& temporary)>& write) {
  const fs::path temporary = temporary_sibling(file);
  try {
    write(temporary);
    fs::rename(temporary, file);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

void write_file_atomically(const fs::path& file, std::string_view content) {
  try {
    replace_file_atomically(file, [&](const fs::path& temporary) {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(file.string() + ": cannot write file (" + std::strerror(errno) + ")");
      out.write(content.data(), static_cast<std::streamsize>(content.size()));
      out.close();
      if (!out) throw std::runtime_error(file.string() + ": cannot write file");
    });
  } catch (const fs::filesystem_error& error) {
    throw std::runtime_error(file.string() + ": cannot write file (" + error.code().message() + ")");
  }
}

void replace_directory_atomically(const fs::path& directory, const std::function<void(const fs::path& temporary)>& write) {
  fs::path target = directory;
  if (target.filename().empty()) target = target.parent_path();
  const fs::path temporary = temporary_sibling(target);
  const fs::path previous = temporary_sibling(target);
  std::error_code ignored;
  try {
    fs::create_directories(temporary);
    write(temporary);
    // A non-empty directory cannot be renamed over: exchange the two, else move the old one aside.
    const bool replacing = fs::exists(target);
    if (replacing) {
      if (!fs::is_directory(target)) throw std::runtime_error(target.string() + ": exists and is not a directory");
      if (exchange_paths(temporary, target)) {
        fs::remove_all(temporary, ignored);
        return;
      }
      fs::rename(target, previous);
    }
    try {
      fs::rename(temporary, target);
    } catch (...) {
      if (replacing) fs::rename(previous, target, ignored);
      throw;
    }
    if (replacing) fs::remove_all(previous, ignored);
  } catch (const fs::filesystem_error& error) {
    fs::remove_all(temporary, ignored);
    throw std::runtime_error(target.string() + ": cannot write folder (" + error.code().message() + ")");
  } catch (...) {
    fs::remove_all(temporary, ignored);
    throw;
  }
}

bool exchange_paths(const fs::path& a, const fs::path& b) {
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
}

namespace {

// The process id a temporary's name carries, or 0 for any other name.
long temporary_owner(const std::string& name) {
  static const std::regex sibling(R"(^\..+\.([0-9]+)-[0-9]+\.tmp$)");
  static const std::regex directory(R"(^\.cvs-[a-z-]+-([0-9]+)-[A-Za-z0-9]{6}$)");
  std::smatch match;
  if (std::regex_match(name, match, sibling) || std::regex_match(name, match, directory)) {
    try {
      return std::stol(match[1].str());
    } catch (const std::exception&) {
    }
  }
  return 0;
}

} // namespace

void remove_stale_temporaries(const fs::path& directory) {
  std::error_code error;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, error)) {
    const long owner = temporary_owner(entry.path().filename().string());
    if (owner <= 0 || owner == static_cast<long>(::getpid())) continue;
    // Signal 0 only asks whether the process exists.
    if (::kill(static_cast<pid_t>(owner), 0) == -1 && errno == ESRCH) stale.push_back(entry.path());
  }
  for (const fs::path& path : stale) fs::remove_all(path, error);
}

TemporaryDirectory::TemporaryDirectory(const fs::path& parent, const std::string& prefix) {
  const std::string pattern = (parent / (prefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr)
    throw std::runtime_error("cannot create a temporary directory " + pattern + ": " + std::strerror(errno));
  path_ = buffer.data();
}

TemporaryDirectory::~TemporaryDirectory() {
  if (keep_) return;
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

} // namespace cvs
