// The version of the code that produced a result, recorded in every results file.
#pragma once

namespace cvs {

// `git describe --always --tags` of the source tree at build time, with "-dirty" when a tracked
// file other than reports/correlation_history.tsv (which `cvs validate` appends to) differs from
// the commit; "unknown" when the tree is not a git checkout with a commit. Defined in a source generated on every build.
const char* code_version();

} // namespace cvs
