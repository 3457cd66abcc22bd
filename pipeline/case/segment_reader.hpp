// A segment of the case ("segments"): its weight or mass, principal moments and axes of inertia,
// contact ellipsoids and named points, in SI.
#pragma once

#include "core/model.hpp"
#include "pipeline/case/case_files.hpp"

namespace cvs {

Segment read_segment(const NamedEntry& entry);

} // namespace cvs
