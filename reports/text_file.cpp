#include "reports/text_file.hpp"

#include <fstream>
#include <stdexcept>

namespace cvs {

void write_text_file(const std::filesystem::path& file, const std::string& text, const std::string& context) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(context + ": cannot write " + file.string());
}

} // namespace cvs
