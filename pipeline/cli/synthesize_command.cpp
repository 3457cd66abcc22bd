// `cvs synthesize`: synthetic measured data of a case with hidden effects, as an ISO-MME folder.
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/diagnosis/synthesize.hpp"
#include "pipeline/json/case_error.hpp"

#include <filesystem>
#include <iostream>

namespace cvs {

namespace {

int synthesize_command(const std::vector<std::string>& arguments) {
  std::filesystem::path case_file, truth_file, out;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    if (arguments[i] == "--truth" && i + 1 < arguments.size()) truth_file = arguments[++i];
    else if (arguments[i] == "--out" && i + 1 < arguments.size()) out = arguments[++i];
    else if (case_file.empty() && arguments[i].rfind("--", 0) != 0) case_file = arguments[i];
    else return usage_error("cvs synthesize: unknown argument " + arguments[i]);
  }
  if (case_file.empty() || truth_file.empty() || out.empty())
    return usage_error("cvs synthesize: needs CASE.json, --truth TRUTH.json and --out DIR");
  try {
    const SynthesisResult result = synthesize(case_file, truth_file, out);
    for (const auto& warning : result.warnings) std::cerr << "warning: " << warning << "\n";
    std::cout << "wrote " << result.directory.string() << " (" << result.channels.size()
              << (result.channels.size() == 1 ? " channel:" : " channels:");
    for (const auto& channel : result.channels) std::cout << " " << channel;
    std::cout << ")\n";
    return 0;
  } catch (const CaseError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
}

} // namespace

const Subcommand synthesize_subcommand{"synthesize", R"(  cvs synthesize CASE.json --truth TRUTH.json --out DIR
                                        synthetic measured data: run the case with the truth's
                                        effects, apply its lab sensor model, write the ISO-MME
                                        test folder DIR (exit 2 on bad input)
)", synthesize_command};

} // namespace cvs
