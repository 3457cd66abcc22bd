// The values of a result channel by name, for tests that read a run's outputs.
#pragma once

#include "core/results.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace cvs::test {

// Throws std::runtime_error when the results have no channel of that name.
inline const std::vector<double>& channel(const Results& results, const std::string& name) {
  const Channel* found = results.find_channel(name);
  if (!found) throw std::runtime_error("no channel " + name);
  return found->values;
}

// Throws std::runtime_error when the results have no scalar of that name.
inline double scalar(const Results& results, const std::string& name) {
  for (const Scalar& s : results.scalars)
    if (s.name == name) return s.value;
  throw std::runtime_error("no scalar " + name);
}

} // namespace cvs::test
