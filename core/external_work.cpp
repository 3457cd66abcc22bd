#include "core/external_work.hpp"

#include "core/vehicle_motion.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

double external_power(const Model& model, const State& state) {
  const Vec3 vehicle = vehicle_acceleration(model.vehicle, state.time);
  double power = 0.0;
  // The inertial force on each CG, m (-a_vehicle), against the CG's velocity in the vehicle.
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    const SegmentWorkspace& segment = state.segments[s];
    power -= model.segments[s].mass * (segment.attitude * vehicle).dot(segment.velocity.tail<3>());
  }
  // A deploying bag's body held in the vehicle: -m (g - a_vehicle) on its CG.
  for (std::size_t b = 0; b < model.airbags.size() && b < state.airbags.size(); ++b) {
    const int body = model.airbags[b].body_segment;
    if (body < 0 || state.airbags[b].full) continue;
    const SegmentWorkspace& segment = state.segments[body];
    power -= model.segments[body].mass * (segment.attitude * (model.gravity - vehicle)).dot(segment.velocity.tail<3>());
  }
  return power;
}

void EnergyBalanceWatch::watch(const Energies& energies, double time) {
  if (!started) {
    first = energies;
    started = true;
  }
  const double imbalance = std::abs(energies.total() - first.total() - (energies.external_work - first.external_work));
  if (imbalance > largest_imbalance) {
    largest_imbalance = imbalance;
    time_of_largest = time;
  }
  scale = std::max({scale, energies.kinetic, std::abs(energies.external_work - first.external_work),
                    std::abs(energies.dissipated - first.dissipated), std::abs(energies.potential - first.potential),
                    std::abs(energies.spring - first.spring)});
}

} // namespace cvs
