// `cvs diagnose CASE.json [--measured DIR] [--depth N] [--out DIR] [-j N]`.
#pragma once

#include <string>
#include <vector>

namespace cvs {

// Runs the diagnosis and writes <out>/diagnosis.json and <out>/index.html (default out/diagnosis/<case name>);
// returns the exit code: 0 done, 2 bad input or a failure.
int diagnose_command(const std::vector<std::string>& arguments);

} // namespace cvs
