// The fuzzers' inputs replayed (tests/fuzz/fuzz_entry_points.hpp): every seed of the committed
// corpus is accepted by its reader, and every input a fuzzer ever found (tests/fuzz/regressions/,
// written there by make fuzz) is now accepted or refused with the reader's own error, nothing
// else escaping.
#include "tests/fuzz/fuzz_entry_points.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace cvs::fuzz {
namespace {

namespace fs = std::filesystem;

using Entry = bool (*)(const std::uint8_t*, std::size_t);

struct FuzzTarget {
  std::string name;
  Entry entry;
};

std::vector<fs::path> inputs_in(const fs::path& folder) {
  std::vector<fs::path> files;
  if (fs::is_directory(folder))
    for (const fs::directory_entry& entry : fs::directory_iterator(folder))
      if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
  return files;
}

bool replay(Entry entry, const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

class FuzzInputs : public testing::TestWithParam<FuzzTarget> {};

TEST_P(FuzzInputs, EverySeedIsAcceptedByItsReader) {
  const std::vector<fs::path> seeds = inputs_in(fs::path(CVS_SOURCE_DIR) / "tests/fuzz/corpus" / GetParam().name);
  ASSERT_GE(seeds.size(), 3u) << "tests/fuzz/make_seed_corpus.sh makes the corpus";
  for (const fs::path& seed : seeds) EXPECT_TRUE(replay(GetParam().entry, seed)) << seed;
}

TEST_P(FuzzInputs, EveryFoundInputIsAcceptedOrRefusedWithTheReadersOwnError) {
  for (const fs::path& input : inputs_in(fs::path(CVS_SOURCE_DIR) / "tests/fuzz/regressions" / GetParam().name))
    EXPECT_NO_THROW(replay(GetParam().entry, input)) << input;
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzInputs,
                         testing::Values(FuzzTarget{"case_loader", case_loader}, FuzzTarget{"iso_mme_reader", iso_mme_reader},
                                         FuzzTarget{"measured_csv_reader", measured_csv_reader},
                                         FuzzTarget{"deck_import", deck_import}),
                         [](const testing::TestParamInfo<FuzzTarget>& info) { return info.param.name; });

} // namespace
} // namespace cvs::fuzz
