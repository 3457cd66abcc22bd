#include "tests/fuzz/fuzz_entry_points.hpp"

#include "pipeline/case/case_loader.hpp"
#include "pipeline/deck/deck_import.hpp"
#include "pipeline/json/case_error.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/measured/measured_data_error.hpp"

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace cvs::fuzz {
namespace {

namespace fs = std::filesystem;

// A scratch folder of this process, removed at exit: cases/ holds links to every folder of the
// committed cases/ (so that "../models/..." resolves from cases/fuzz_input/) and measured/ links
// to the committed measured/.
class Scratch {
 public:
  Scratch() : root_(fs::temp_directory_path() / ("cvs_fuzz_" + std::to_string(::getpid()))) {
    fs::remove_all(root_);
    fs::create_directories(root_ / "cases" / "fuzz_input");
    const fs::path source = CVS_SOURCE_DIR;
    for (const fs::directory_entry& entry : fs::directory_iterator(source / "cases"))
      if (entry.is_directory()) fs::create_directory_symlink(entry.path(), root_ / "cases" / entry.path().filename());
    fs::create_directory_symlink(source / "measured", root_ / "measured");
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

const Scratch& scratch() {
  static const Scratch folder;
  return folder;
}

void write_file(const fs::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

// A packed file name is kept when it is a plain name, or one in Channel/: nothing else is written.
bool plain_file_name(std::string_view name) {
  if (name.substr(0, 8) == "Channel/") name.remove_prefix(8);
  if (name.empty() || name.size() > 64 || name == "." || name == "..") return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) return false;
  return true;
}

// True when `read` returns, false when it throws the reader's own error; anything else escapes.
template <typename ReadersError, typename Read>
bool accepted(Read read) {
  try {
    read();
  } catch (const ReadersError&) {
    return false;
  }
  return true;
}

} // namespace

bool case_loader(const std::uint8_t* data, std::size_t size) {
  const fs::path file = scratch().root() / "cases" / "fuzz_input" / "input.json";
  write_file(file, std::string_view(reinterpret_cast<const char*>(data), size));
  return accepted<CaseError>([&] { (void)load_case(file); });
}

bool iso_mme_reader(const std::uint8_t* data, std::size_t size) {
  const fs::path folder = scratch().root() / "iso_mme_input";
  fs::remove_all(folder);
  fs::create_directories(folder / "Channel");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string name, content;
  const auto flush = [&] {
    if (plain_file_name(name)) write_file(folder / name, content);
    content.clear();
  };
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (line.substr(0, iso_mme_section_marker.size()) == iso_mme_section_marker) {
      flush();
      name = std::string(line.substr(iso_mme_section_marker.size()));
    } else {
      content.append(line);
      content.push_back('\n');
    }
    start = end + 1;
  }
  flush();
  return accepted<MeasuredDataError>([&] { (void)read_iso_mme(folder); });
}

bool measured_csv_reader(const std::uint8_t* data, std::size_t size) {
  const fs::path file = scratch().root() / "input.csv";
  write_file(file, std::string_view(reinterpret_cast<const char*>(data), size));
  return accepted<MeasuredDataError>([&] { (void)read_measured_csv(file); });
}

bool deck_import(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return accepted<DeckError>([&] { (void)import_printed_deck(text, "input.txt", "input"); });
}

} // namespace cvs::fuzz
