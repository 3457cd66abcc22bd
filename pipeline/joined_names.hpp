// "a, b, c": the names an error message or a page lists (allowed keys, known units, versions).
#pragma once

#include <string>
#include <vector>

namespace cvs {

inline std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

} // namespace cvs
