#include "core/quasi_static.hpp"

#include "core/airbag_equilibrium.hpp"
#include "core/outputs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace cvs {

double prescribed_displacement(const PrescribedMotion& motion, double time) {
  const auto& t = motion.time;
  if (t.empty()) return 0.0;
  if (time <= t.front()) return motion.displacement.front();
  if (time >= t.back()) return motion.displacement.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
  const double fraction = (time - t[k - 1]) / (t[k] - t[k - 1]);
  return motion.displacement[k - 1] + fraction * (motion.displacement[k] - motion.displacement[k - 1]);
}

namespace {

// Every segment's pose at `time`: its free joint's initial state moved by its prescribed motions.
std::vector<SegmentPose> poses_at(const Model& model, double time) {
  std::vector<SegmentPose> poses(model.segments.size());
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    const JointInitialState& initial = model.initial_state[model.joint_of_segment[s]];
    poses[s].position = initial.position;
    poses[s].attitude = initial.relative_rotation;
  }
  for (const PrescribedMotion& motion : model.prescribed_motions)
    poses[motion.segment].position += prescribed_displacement(motion, time) * motion.direction;
  return poses;
}

void check_model(const Model& model) {
  if (!model.harnesses.empty())
    throw std::invalid_argument("harness " + model.harnesses.front().name + ": a quasi-static analysis has no belts");
  if (!model.contacts.empty())
    throw std::invalid_argument("contact " + model.contacts.front().name +
                                ": a quasi-static analysis has air bag contacts only (no force-deflection contacts)");
  for (const Joint& joint : model.joints)
    if (joint.type != JointType::free)
      throw std::invalid_argument("joint " + joint.name +
                                  ": a quasi-static analysis places segments by their free joints' initial state only");
  using Kind = OutputRequest::Kind;
  for (const OutputRequest& request : model.outputs)
    if (request.kind != Kind::airbag && request.kind != Kind::airbag_contact && request.kind != Kind::prescribed_motion &&
        request.kind != Kind::segment_position)
      throw std::invalid_argument("output " + request.name +
                                  ": a quasi-static analysis gives air bag, air bag contact, prescribed motion and "
                                  "segment position outputs only");
}

double airbag_value(const Airbag& bag, const AirbagEquilibrium& now, const AirbagEquilibrium& start, int component) {
  switch (component) {
    case 0: return now.gauge_pressure;
    case 1: return now.gauge_pressure + bag.ambient_pressure;
    case 2: return now.gas_volume();
    case 3: return now.gas_volume() - start.gas_volume();
    case 4: return (now.gas_volume() - start.gas_volume()) / start.gas_volume();
    case 5: return now.penetration_volume;
    case 6: return now.travel;
    // Pre-inflated and closed: full size, no gas let in or out, full.
    case 7: return 1.0;
    case 8:
    case 9: return 0.0;
    default: return 1.0;
  }
}

double contact_value(const Airbag& bag, const AirbagEquilibrium& now, int contact, int component) {
  const BagPenetration& penetration = now.contacts[contact];
  const bool touching = penetration.in_contact();
  const double force = touching ? now.gauge_pressure * bag.contacts[contact].area_factor * penetration.area : 0.0;
  switch (component) {
    case 0:
    case 8: return force;
    case 1:
    case 2:
    case 3: return force * penetration.direction[component - 1] + now.friction_forces[contact][component - 1];
    case 7: return now.friction_forces[contact].norm();
    case 4: return touching ? penetration.area : 0.0;
    case 5: return penetration.depth;
    default: return touching ? penetration.volume : 0.0;
  }
}

} // namespace

Results simulate_quasi_static(const Model& model) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_model(model);
  Results results;
  results.case_name = model.name;
  OutputRecorder recorder(model, results);
  std::vector<std::unique_ptr<AirbagEquilibriumSolver>> solvers;
  std::vector<AirbagEquilibrium> starts;
  for (int b = 0; b < static_cast<int>(model.airbags.size()); ++b)
    solvers.push_back(std::make_unique<AirbagEquilibriumSolver>(model, b));

  const double interval = model.solver.output_interval;
  const long samples = std::lround(std::floor(model.solver.end_time / interval + 1e-9)) + 1;
  long iterations = 0;
  double previous_time = 0.0;
  for (long k = 0; k < samples; ++k) {
    const double time = std::min(k * interval, model.solver.end_time);
    const std::vector<SegmentPose> poses = poses_at(model, time);
    for (std::size_t b = 0; b < solvers.size(); ++b) {
      try {
        if (k == 0)
          starts.push_back(solvers[b]->start(poses));
        else
          solvers[b]->advance(poses, time - previous_time);
      } catch (const std::runtime_error& error) {
        throw std::runtime_error(std::string(error.what()) + " at t = " + std::to_string(time) + " s");
      }
      iterations += solvers[b]->current().iterations;
    }
    recorder.record_values(model, time, [&](int r, int component) {
      const OutputRequest& request = model.outputs[r];
      switch (request.kind) {
        case OutputRequest::Kind::airbag:
          return airbag_value(model.airbags[request.airbag], solvers[request.airbag]->current(), starts[request.airbag],
                              component);
        case OutputRequest::Kind::airbag_contact:
          return contact_value(model.airbags[request.airbag], solvers[request.airbag]->current(), request.contact, component);
        case OutputRequest::Kind::prescribed_motion:
          return prescribed_displacement(model.prescribed_motions[request.motion], time);
        default: {
          const SegmentPose& pose = poses[request.segment];
          const Vec3 point = pose.position + pose.attitude.transpose() * request.point;
          return component == 3 ? point.norm() : point[component];
        }
      }
    });
    previous_time = time;
  }
  results.solver.method = "quasi_static";
  results.solver.relative_tolerance = airbag_residual_tolerance;
  results.solver.steps = samples;
  results.solver.rhs_evaluations = iterations;
  results.solver.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return results;
}

} // namespace cvs
