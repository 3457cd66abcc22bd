// `cvs reference`: the verification cases' exact reference curves written.
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/measured/reference_data.hpp"

#include <filesystem>
#include <iostream>

namespace cvs {

namespace {

int reference_command(const std::vector<std::string>& arguments) {
  const std::filesystem::path out = arguments.size() == 2 && arguments[0] == "--out" ? arguments[1] : "measured/verification";
  write_reference_curves(out);
  std::cout << "wrote " << out.string() << "\n";
  return 0;
}

} // namespace

const Subcommand reference_subcommand{"reference", R"(  cvs reference [--out DIR]             write the verification cases' exact reference curves
                                        (default measured/verification)
)", reference_command};

} // namespace cvs
