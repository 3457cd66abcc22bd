// Text hygiene for the report generator: valid UTF-8 without control characters, and HTML escaping.
#pragma once

#include <string>
#include <string_view>

namespace cvs {

// `text` with every invalid UTF-8 sequence and every control character other than tab, line feed
// and carriage return replaced by U+FFFD, so that it is safe in an HTML page, an SVG (XML) file or
// a gnuplot string.
std::string sanitize_utf8(std::string_view text);

// sanitize_utf8(text) with & < > " ' replaced by character references: safe as element content and
// inside a quoted attribute value.
std::string html_escape(std::string_view text);

} // namespace cvs
