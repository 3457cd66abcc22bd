// SHA-256 (FIPS 180-4) of a byte string, used to fingerprint case files in results.
#pragma once

#include <string>
#include <string_view>

namespace cvs {

// The 64-character lower-case hexadecimal SHA-256 digest of `bytes`.
std::string sha256_hex(std::string_view bytes);

} // namespace cvs
