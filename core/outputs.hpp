// Sampling of the channels a case asks for (Model::outputs) into Results.
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"
#include "core/state.hpp"

#include <vector>

namespace cvs {

// Total mechanical energies of the system, J (potential of gravity with Z down: -m g . r).
struct Energies {
  double kinetic = 0.0;
  double potential = 0.0;
  double spring = 0.0;
  double dissipated = 0.0;
  double external_work = 0.0; // the vehicle's, which total() - total at t = 0 should equal
  double total() const { return kinetic + potential + spring + dissipated; }
};
Energies compute_energies(const Model& model, const State& state);

// Acceleration of a point fixed in a segment, inertial (vehicle motion included), segment axes.
Vec3 point_acceleration(const State& state, int segment, const Vec3& point);

class OutputRecorder {
public:
  // Creates one channel per requested component in `results`.
  OutputRecorder(const Model& model, Results& results);
  // Appends one sample; the state must have forward_dynamics and compute_joint_reactions done.
  void record(const Model& model, const State& state, double time);
  // After the last sample: applies the accelerometers' sensor terms (effects) to their records.
  void finish(const Model& model);
  // Appends one sample of analyses without a State (quasi-static): value_of(request, component)
  // gives each requested component's SI value, the component an index into output_components.
  template <class ValueOf>
  void record_values(const Model& model, double time, const ValueOf& value_of) {
    results_.time.push_back(time);
    for (const Source& source : sources_)
      results_.channels[source.channel].values.push_back(value_of(source.request, source.component) *
                                                         model.outputs[source.request].scale);
  }

private:
  struct Source {
    int request = 0;
    int component = 0; // index into the kind's component list
    int channel = 0;
  };
  Results& results_;
  std::vector<Source> sources_;
  std::vector<int> sensor_record_of_request_; // index into Results::sensor_records, or -1
};

// Rewrites the accelerometer channels of `results` from their rigid-body records with the sensor
// axes and terms `model` has now: a sensor effect enabled after the run acts as if it had been
// there (the dynamics do not depend on sensors). `model` is the run's model, its output requests
// the same but for their sensor axes and terms.
void apply_sensor_terms(const Model& model, Results& results);

// Whether an output of this kind reads what the dynamics compute (accelerations, joint torques,
// angles and reactions, contact forces, energies), or only the positions and velocities that
// compute_kinematics gives.
bool output_needs_dynamics(OutputRequest::Kind kind);
// Whether any of the model's outputs does.
bool any_output_needs_dynamics(const Model& model);

// The component names of an output kind, in order (used by the loader to check requests).
const std::vector<std::string>& output_components(OutputRequest::Kind kind, JointType joint_type = JointType::ball);

} // namespace cvs
