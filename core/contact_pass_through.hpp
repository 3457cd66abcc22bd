// A contact's ellipsoid that comes to lie wholly behind its plane's face between two accepted steps
// has gone through the plane, where the contact ends (ATB PLELP): a step longer than the contact
// jumped it (the contact's onset is a root of a measure that is positive only while they overlap,
// so a step that starts before and ends past the whole overlap sees none), or the force let the
// body through. Either way the run's physics is wrong there, and the run says so, with the times
// and the step that did it.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

#include <string>
#include <vector>

namespace cvs {

struct PassThroughWatch {
  std::vector<signed char> behind; // per contact: 1 wholly behind its plane, 0 not, -1 not a plane contact
  std::vector<long> crossings;    // per contact: times it went through
  std::vector<double> first_from, first_to; // s: the first accepted step it went through in
  double previous_time = 0.0;
};

// At the start (after compute_kinematics).
PassThroughWatch start_pass_through_watch(const Model& model, const State& state, double time);
// After each accepted step (after compute_kinematics).
void watch_pass_through(const Model& model, const State& state, double time, PassThroughWatch& watch);
// One message per contact that went through its plane, e.g. for the results' messages.
std::vector<std::string> pass_through_messages(const Model& model, const PassThroughWatch& watch);

} // namespace cvs
