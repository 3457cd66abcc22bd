// What a simulation produces: sampled channels and scalars with their units, plus solver
// statistics. Written to HDF5 by pipeline/results_file.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace cvs {

struct Channel {
  std::string name;        // e.g. "joint.P.force.x"
  std::string unit;        // e.g. "lb", "deg", "g"
  std::string description; // what it measures, in words
  std::string source;      // model element it comes from, e.g. "segment PEND", "joint P"
  std::vector<double> values; // one per sample of Results::time
};

struct Scalar {
  std::string name;
  double value = 0.0;
  std::string unit;
  std::string description;
};

struct SolverStatistics {
  std::string method;        // "adams", "bdf", or "quasi_static" (steps: equilibria; rhs_evaluations: Newton iterations)
  double relative_tolerance = 0.0;
  double absolute_tolerance = 0.0;
  long steps = 0;
  long rhs_evaluations = 0;
  long events = 0;           // root-found events handled (locks, unlocks, stop impulses)
  long reinitializations = 0;
  double wall_seconds = 0.0;
  // Empty when the run reached its end time; else why it stopped before, with the time (the
  // channels end there).
  std::string stopped_early;
};

// One accelerometer's rigid-body reading before its sensor axes and terms (effects) act: the
// acceleration of its point in segment axes, m/s^2, per sample, and the channels it feeds. Kept so
// that sensor effects can act again on the same run (core/outputs.hpp apply_sensor_terms); not
// written to files.
struct SensorRecord {
  int request = 0;                 // index into Model::outputs
  std::vector<int> channels;       // indices into Results::channels
  std::vector<int> components;     // per channel: 0 x, 1 y, 2 z, 3 resultant
  std::vector<std::array<double, 3>> rigid_acceleration; // segment axes
};

// Where the model's bodies and belts are at a few times, for side views and animations (the
// report compared the model with the films by the VIEW program's drawings, Figures 5-1 and 5-3).
// Reference axes, m. Attitudes are rows = segment axes in reference axes (as State).
// segment -1: placed in reference (vehicle) axes, e.g. an air bag's reaction panel or the bag.
struct KinematicEllipsoid {
  int segment = 0;
  std::array<double, 3> semi_axes{};
  std::array<double, 3> center{};          // in the segment, from its CG (segment -1: reference axes)
  std::array<double, 9> orientation{};     // rows: the ellipsoid's axes in segment axes (or reference axes)
};
struct KinematicFrame {
  double time = 0.0;
  std::vector<std::array<double, 3>> positions;  // per segment, its CG
  std::vector<std::array<double, 9>> attitudes;  // per segment, row-major
  std::vector<std::vector<std::array<double, 3>>> belts; // per belt, its vertices in play, in order
  std::vector<KinematicEllipsoid> airbags;               // per bag, at its current size and place (segment -1)
};
struct Kinematics {
  std::vector<std::string> segments;
  std::vector<KinematicEllipsoid> ellipsoids;
  std::vector<std::string> planes;
  std::vector<std::array<double, 9>> plane_corners; // P1, P2, P3
  std::vector<std::string> belts;
  std::vector<std::string> airbags;
  std::vector<KinematicFrame> frames;
};

struct Results {
  std::string case_name;
  std::vector<double> time;  // s
  std::vector<Channel> channels;
  std::vector<Scalar> scalars;
  SolverStatistics solver;
  std::vector<std::string> messages; // warnings the run produced (e.g. inconsistent input)
  std::vector<SensorRecord> sensor_records; // one per accelerometer request
  Kinematics kinematics;                    // frames at kinematic_frame_interval (empty for quasi-static runs)

  const Channel* find_channel(const std::string& name) const {
    for (const auto& channel : channels)
      if (channel.name == name) return &channel;
    return nullptr;
  }
  const Scalar* find_scalar(const std::string& name) const {
    for (const auto& scalar : scalars)
      if (scalar.name == name) return &scalar;
    return nullptr;
  }
};

} // namespace cvs
