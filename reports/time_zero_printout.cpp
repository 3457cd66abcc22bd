#include "reports/time_zero_printout.hpp"

#include <cstdio>
#include <vector>

namespace cvs {

namespace {

// One row: the name, then each channel's first value (or "-").
std::string row_of(const Results& results, const std::string& name, const std::vector<std::string>& channels) {
  char cell[32];
  std::snprintf(cell, sizeof cell, "%-8s", name.c_str());
  std::string row = cell;
  for (const std::string& channel : channels) {
    const Channel* found = results.find_channel(channel);
    if (found && !found->values.empty()) std::snprintf(cell, sizeof cell, " %12.6g", found->values.front());
    else std::snprintf(cell, sizeof cell, " %12s", "-");
    row += cell;
  }
  return row + "\n";
}

std::vector<std::string> names_with_suffix(const Results& results, const std::string& prefix, const std::string& suffix) {
  std::vector<std::string> names;
  for (const Channel& channel : results.channels) {
    const std::string& n = channel.name;
    if (n.size() > prefix.size() + suffix.size() && n.rfind(prefix, 0) == 0 && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.push_back(n.substr(prefix.size(), n.size() - prefix.size() - suffix.size()));
  }
  return names;
}

std::vector<std::string> channels_of(const std::string& stem, const std::vector<std::string>& groups, const std::vector<std::string>& components) {
  std::vector<std::string> channels;
  for (const std::string& group : groups)
    for (const std::string& component : components) channels.push_back(stem + "." + group + "." + component);
  return channels;
}

} // namespace

std::string time_zero_printout(const Results& results) {
  const double time = results.time.empty() ? 0.0 : results.time.front();
  char title[96];
  std::snprintf(title, sizeof title, "MAIN3D FUNCTIONS FOR TIME = %.6g SEC.\n\n", time);
  std::string text = title;
  const std::vector<std::string> segments = names_with_suffix(results, "", ".orientation.yaw");
  text += "SEGMENT  ANGULAR ROTATION (DEG)                  ANGULAR VELOCITY (RAD/SEC.)             ANGULAR ACCELERATION (RAD/SEC.**2)\n";
  text += "                 YAW        PITCH         ROLL            X            Y            Z            X            Y            Z\n";
  for (const std::string& segment : segments) {
    std::vector<std::string> channels = channels_of(segment, {"orientation"}, {"yaw", "pitch", "roll"});
    for (const std::string& c : channels_of(segment, {"angular_velocity", "angular_accel"}, {"x", "y", "z"})) channels.push_back(c);
    text += row_of(results, segment, channels);
  }
  text += "\nSEGMENT  LINEAR POSITION (IN.)                   LINEAR VELOCITY (IN./SEC.)              LINEAR ACCELERATIONS (G'S)\n";
  text += "                   X            Y            Z            X            Y            Z            X            Y            Z\n";
  for (const std::string& segment : segments) text += row_of(results, segment, channels_of(segment, {"position", "velocity", "accel"}, {"x", "y", "z"}));
  text += "\nJOINT    JOINT FORCES (LB.)                      JOINT TORQUES (IN. LB.)\n";
  text += "                   X            Y            Z            X            Y            Z\n";
  for (const std::string& joint : names_with_suffix(results, "joint.", ".force.x"))
    text += row_of(results, joint, channels_of("joint." + joint, {"force", "torque"}, {"x", "y", "z"}));
  return text;
}

} // namespace cvs
