#include "pipeline/diagnosis/diagnosis_summary.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <system_error>
#include <tuple>

namespace cvs {

namespace fs = std::filesystem;

namespace {

bool is_diagnosis_page(const fs::path& directory) {
  std::error_code ec;
  return fs::is_regular_file(directory / "index.html", ec) && fs::is_regular_file(directory / "diagnosis.json", ec);
}

std::string json_text(const nlohmann::json& document, const char* key) {
  const auto found = document.find(key);
  return found != document.end() && found->is_string() ? found->get<std::string>() : std::string();
}

double json_number(const nlohmann::json& document, const char* key) {
  const auto found = document.find(key);
  return found != document.end() && found->is_number() ? found->get<double>() : NAN;
}

DiagnosisSummary read_summary(const fs::path& page, const fs::path& root) {
  DiagnosisSummary summary;
  summary.page = page;
  std::error_code ec;
  const fs::path name = fs::relative(page, root, ec);
  summary.case_name = ec || name.empty() || name == "." ? page.filename().string() : name.generic_string();

  std::ifstream in(page / "diagnosis.json", std::ios::binary);
  const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
  if (document.is_discarded() || !document.is_object()) {
    summary.error = "diagnosis.json is not a JSON object";
    return summary;
  }
  if (const std::string case_name = json_text(document, "case"); !case_name.empty()) summary.case_name = case_name;
  summary.verdict = json_text(document, "verdict");
  summary.reason = json_text(document, "reason");
  summary.rating_before = json_number(document, "rating_before");
  summary.rating_after = json_number(document, "rating_after");
  summary.noise_floor = json_number(document, "noise_floor");
  summary.noise_floor_tolerance = json_number(document, "noise_floor_tolerance");
  // The fix's effects and corrections, which only an explained or parameter verdict has.
  const auto fix = document.find("fix");
  if (verdict_offers_fix(summary.verdict) && fix != document.end() && fix->is_object()) {
    for (const auto& [key, name] : {std::pair<const char*, const char*>{"effects", "type"}, {"parameters", "correction"}})
      if (const auto entries = fix->find(key); entries != fix->end() && entries->is_array())
        for (const nlohmann::json& entry : *entries)
          if (entry.is_object())
            summary.effects += (summary.effects.empty() ? "" : ", ") + json_text(entry, name) + " on " + json_text(entry, "on");
  }
  return summary;
}

// The page directories under `root`, as find_diagnosis_summaries describes.
std::vector<fs::path> diagnosis_pages(const fs::path& root) {
  std::vector<fs::path> pages;
  if (is_diagnosis_page(root)) return {root};
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code entry_ec;
    if (!it->is_directory(entry_ec)) continue;
    const std::string name = it->path().filename().string();
    if (name.empty() || name.front() == '.') { // staging directories, hidden ones
      it.disable_recursion_pending();
      continue;
    }
    if (is_diagnosis_page(it->path())) {
      pages.push_back(it->path());
      it.disable_recursion_pending();
    } else if (it.depth() >= 5) {
      it.disable_recursion_pending();
    }
  }
  return pages;
}

} // namespace

std::vector<DiagnosisSummary> find_diagnosis_summaries(const fs::path& root) {
  std::vector<DiagnosisSummary> summaries;
  std::error_code ec;
  if (root.empty() || !fs::is_directory(root, ec)) return summaries;
  for (const fs::path& page : diagnosis_pages(root)) summaries.push_back(read_summary(page, root));
  std::stable_sort(summaries.begin(), summaries.end(), [](const DiagnosisSummary& a, const DiagnosisSummary& b) {
    return std::tie(a.case_name, a.page) < std::tie(b.case_name, b.page);
  });
  return summaries;
}

} // namespace cvs
