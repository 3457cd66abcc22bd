#include "core/contact_pass_through.hpp"

#include "core/plane_geometry.hpp"

#include <cmath>
#include <cstdio>

namespace cvs {

namespace {

// The contact's ellipsoid lies wholly behind its plane (ATB's end of the contact); `centre` gets
// its centre, reference axes.
bool wholly_behind(const Model& model, const State& state, const Contact& contact, Vec3& centre) {
  const SegmentWorkspace& segment = state.segments[contact.segment];
  const Ellipsoid& ellipsoid = model.segments[contact.segment].ellipsoids[contact.ellipsoid];
  const PlaneGeometry& plane = state.planes[contact.plane];
  const EllipsoidPlaneDeflection deflection =
      ellipsoid_plane_deflection(plane, ellipsoid, segment.attitude, segment.position, contact.contact_point_factor);
  centre = segment.position + segment.attitude.transpose() * ellipsoid.center;
  return deflection.centre_through_plane && deflection.deflection > 0.0;
}

} // namespace

PassThroughWatch start_pass_through_watch(const Model& model, const State& state, double time) {
  PassThroughWatch watch;
  const std::size_t count = model.contacts.size();
  watch.behind.assign(count, -1);
  watch.crossings.assign(count, 0);
  watch.first_from.assign(count, 0.0);
  watch.first_to.assign(count, 0.0);
  watch.previous_time = time;
  for (std::size_t c = 0; c < count; ++c) {
    const Contact& contact = model.contacts[c];
    if (contact.target != Contact::Target::plane) continue;
    Vec3 centre;
    watch.behind[c] = wholly_behind(model, state, contact, centre) ? 1 : 0;
  }
  return watch;
}

void watch_pass_through(const Model& model, const State& state, double time, PassThroughWatch& watch) {
  for (std::size_t c = 0; c < model.contacts.size(); ++c) {
    if (watch.behind[c] < 0) continue;
    const Contact& contact = model.contacts[c];
    Vec3 centre;
    const bool behind = wholly_behind(model, state, contact, centre);
    // Not wholly behind before, wholly behind now, over the plane's face.
    if (watch.behind[c] == 0 && behind && face_contains(state.planes[contact.plane], centre)) {
      if (watch.crossings[c] == 0) {
        watch.first_from[c] = watch.previous_time;
        watch.first_to[c] = time;
      }
      ++watch.crossings[c];
    }
    watch.behind[c] = behind ? 1 : 0;
  }
  watch.previous_time = time;
}

std::vector<std::string> pass_through_messages(const Model& model, const PassThroughWatch& watch) {
  std::vector<std::string> messages;
  for (std::size_t c = 0; c < model.contacts.size(); ++c) {
    if (watch.crossings[c] == 0) continue;
    const Contact& contact = model.contacts[c];
    const std::string times = watch.crossings[c] == 1 ? "once" : "and " + std::to_string(watch.crossings[c] - 1) + " more times";
    char text[500];
    std::snprintf(text, sizeof text,
                  "contact %s: the ellipsoid of %s went through plane %s between t = %.6g and %.6g s (a step of %.3g s) "
                  "%s; its forces there are missing: set a smaller max_step, or check the contact's force function",
                  contact.name.c_str(), model.segments[contact.segment].name.c_str(), model.planes[contact.plane].name.c_str(),
                  watch.first_from[c], watch.first_to[c], watch.first_to[c] - watch.first_from[c],
                  times.c_str());
    messages.emplace_back(text);
  }
  return messages;
}

} // namespace cvs
