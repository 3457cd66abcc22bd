#include "pipeline/run/results_xdmf.hpp"

#include "pipeline/files/atomic_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace cvs {

namespace {

// Text safe inside an XML attribute or element.
std::string xdmf_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xdmf_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Values written into the XDMF itself, each the shortest text that reads back to the same double.
template <std::size_t Width>
std::string inline_values(const std::vector<std::array<double, Width>>& rows) {
  std::string text = "<DataItem Dimensions=\"" + std::to_string(rows.size()) + " " + std::to_string(Width) +
                     "\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">";
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < Width; ++c) text += (r || c ? " " : "") + xdmf_number(rows[r][c]);
  return text + "</DataItem>";
}

} // namespace

std::vector<std::size_t> xdmf_sample_indices(const Results& results, std::size_t most) {
  std::vector<std::size_t> indices;
  const std::vector<double>& time = results.time;
  if (time.empty()) return indices;
  if (!results.kinematics.frames.empty()) {
    for (const KinematicFrame& frame : results.kinematics.frames) {
      const auto after = std::lower_bound(time.begin(), time.end(), frame.time);
      std::size_t index = static_cast<std::size_t>(std::min(after - time.begin(), static_cast<std::ptrdiff_t>(time.size() - 1)));
      if (index > 0 && std::abs(time[index - 1] - frame.time) <= std::abs(time[index] - frame.time)) --index;
      indices.push_back(index);
    }
    return indices;
  }
  const std::size_t stride = std::max<std::size_t>(1, (time.size() + most - 1) / std::max<std::size_t>(most, 1));
  for (std::size_t index = 0; index < time.size(); index += stride) indices.push_back(index);
  return indices;
}

std::string results_xdmf(const Results& results) {
  const Kinematics& kinematics = results.kinematics;
  const bool with_frames = !kinematics.frames.empty();
  const std::size_t segments = kinematics.segments.size();
  const std::vector<std::size_t> indices = xdmf_sample_indices(results);

  std::string text = "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
                     "<Xdmf Version=\"3.0\">\n<Domain>\n"
                     "<Grid Name=\"" + xdmf_escaped(results.case_name.empty() ? std::string("run") : results.case_name) +
                     "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  // The segments' names, in the order of the points.
  std::string names;
  for (const auto& name : kinematics.segments) names += (names.empty() ? "" : " ") + xdmf_escaped(name);
  if (with_frames) text += "<Information Name=\"segments\" Value=\"" + names + "\"/>\n";
  for (std::size_t g = 0; g < indices.size(); ++g) {
    const std::size_t sample = indices[g];
    const std::size_t points = with_frames ? segments : 1;
    const double time = with_frames ? kinematics.frames[g].time : results.time[sample];
    text += "<Grid Name=\"frame " + std::to_string(g) + "\" GridType=\"Uniform\">\n<Time Value=\"" + xdmf_number(time) + "\"/>\n";
    text += "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(points) + "\" NodesPerElement=\"1\"/>\n";
    text += "<Geometry GeometryType=\"XYZ\">";
    if (with_frames)
      text += inline_values(kinematics.frames[g].positions);
    else
      text += "<DataItem Dimensions=\"1 3\" Format=\"XML\">0 0 0</DataItem>";
    text += "</Geometry>\n";
    if (with_frames) {
      text += "<Attribute Name=\"attitude\" AttributeType=\"Tensor\" Center=\"Node\">" +
              inline_values(kinematics.frames[g].attitudes) + "</Attribute>\n";
      text += "<Attribute Name=\"segment\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" +
              std::to_string(segments) + "\" NumberType=\"Int\" Format=\"XML\">";
      for (std::size_t s = 0; s < segments; ++s) text += (s ? " " : "") + std::to_string(s);
      text += "</DataItem></Attribute>\n";
    }
    for (const Channel& channel : results.channels)
      text += "<Attribute Name=\"" + xdmf_escaped(channel.name) + "\" Center=\"Grid\"><DataItem Dimensions=\"1\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" +
              xdmf_number(sample < channel.values.size() ? channel.values[sample] : std::nan("")) + "</DataItem></Attribute>\n";
    text += "</Grid>\n";
  }
  return text + "</Grid>\n</Domain>\n</Xdmf>\n";
}

std::filesystem::path xdmf_path_of(const std::filesystem::path& results_file) {
  std::filesystem::path path = results_file;
  return path.replace_extension(".xdmf");
}

void write_results_xdmf(const Results& results, const std::filesystem::path& results_file) {
  write_file_atomically(xdmf_path_of(results_file), results_xdmf(results));
}

} // namespace cvs
