// Physics gates: checks that a run's physics did not go wrong, made on every run before its
// ratings are trusted (pipeline/run/run_case). A tripped gate marks the run: its message goes to
// the results file's /messages ("physics gate <name>: ..."), the report shows it beside the
// ratings, and `cvs validate --check` does not accept a marked run. The gates and their limits:
//   non_finite_output     a channel holds NaN or an infinity (the integration broke down)
//   acceleration_above_1000_g   an acceleration channel beyond 1000 g: no segment of a dummy in
//                         these tests comes near it (the largest head is 188 g on the air bag, a
//                         flailing arm reaches 350 g; the era's accelerometers ranged to 2000 g),
//                         so the integration went wrong
//   deflection_beyond_function  a contact deflected past its force-deflection function's last
//                         point, where CVS holds the force (core/force_function): the run leans
//                         on a force nobody measured
//   hic_above_10000       a HIC36 above 10,000 on a channel the case rates for injury, the field's
//                         known sign of a broken run (published values above 10,000 come from
//                         numerical spikes, not from heads)
//   energy_imbalance_above_1_percent  the energy the model keeps (kinetic, potential, spring,
//                         dissipated) changed by more than the vehicle's work on it, by over 1 % of
//                         the largest energy at play (core/external_work's scalars): energy came
//                         from nowhere or went nowhere. The committed cases close it to 0.1 % (the
//                         harness sleds, whose belts rebalance between steps) and below 1e-5 % (the
//                         rest)
//   quaternion_drift_above_1_percent  a ball or free joint's quaternion left unit length by over
//                         1 % (core/kinematics): the joints hold exactly, but the attitudes the
//                         integration carries have drifted (the committed cases stay below 1e-4)
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"

#include <string>
#include <vector>

namespace cvs {

constexpr double gate_acceleration_limit_g = 1000.0;
constexpr double gate_hic_limit = 10000.0;
constexpr double gate_energy_imbalance_limit = 0.01;  // of the largest energy at play
constexpr double gate_quaternion_drift_limit = 0.01;

// A gate a run tripped.
struct PhysicsGate {
  std::string name;    // e.g. "hic_above_10000"
  std::string message; // what tripped it: the channel, the value and the time
};

// The gates the run of `model` trips, in the order above; `injury_channels` are the resultant
// accelerations the case rates for injury (LoadedCase::injury_channels; missing ones are skipped).
std::vector<PhysicsGate> physics_gates(const Model& model, const Results& results, const std::vector<std::string>& injury_channels);

} // namespace cvs
