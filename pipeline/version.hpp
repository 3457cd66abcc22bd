// The version of the code that produced a result, recorded in every results file.
#pragma once

namespace cvs {

// `git describe --always --dirty --tags` of the source tree at build time, or "unknown" when
// the tree is not a git checkout with a commit. Defined in a source generated on every build.
const char* code_version();

} // namespace cvs
