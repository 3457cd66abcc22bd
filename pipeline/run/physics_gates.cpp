#include "pipeline/run/physics_gates.hpp"

#include "pipeline/metrics/injury_summary.hpp"
#include "pipeline/signal/signal.hpp"
#include "pipeline/units/measured_units.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace cvs {

namespace {

std::string at_time(const Results& results, std::size_t sample) {
  char text[48];
  std::snprintf(text, sizeof text, " at %.4f s", sample < results.time.size() ? results.time[sample] : 0.0);
  return text;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

} // namespace

std::vector<PhysicsGate> physics_gates(const Model& model, const Results& results, const std::vector<std::string>& injury_channels) {
  std::vector<PhysicsGate> gates;
  // The first sample that is not a number, of each channel.
  for (const Channel& channel : results.channels)
    for (std::size_t k = 0; k < channel.values.size(); ++k)
      if (!std::isfinite(channel.values[k])) {
        gates.push_back({"non_finite_output", channel.name + " is " + number(channel.values[k]) + at_time(results, k)});
        break;
      }
  // The largest magnitude of each acceleration channel, in g.
  for (const Channel& channel : results.channels) {
    const auto unit = find_measured_unit(channel.unit);
    if (!unit || unit->dimension != Dimension::acceleration) continue;
    const double g_per_unit = unit->si_per_unit / standard_gravity;
    std::size_t largest = 0;
    double peak = 0.0;
    for (std::size_t k = 0; k < channel.values.size(); ++k)
      if (std::abs(channel.values[k]) * g_per_unit > peak) {
        peak = std::abs(channel.values[k]) * g_per_unit;
        largest = k;
      }
    if (peak > gate_acceleration_limit_g)
      gates.push_back({"acceleration_above_1000_g", channel.name + " reaches " + number(peak) + " g" + at_time(results, largest)});
  }
  // Each contact's largest deflection (core/simulate's scalar) against its function's last point.
  for (const Contact& contact : model.contacts) {
    const double last_point = contact.force_deflection.parts.empty() ? 0.0 : contact.force_deflection.parts.back().end;
    if (!std::isfinite(last_point)) continue;
    if (const Scalar* deflection = results.find_scalar(contact.name + ".largest_deflection"); deflection && deflection->value > last_point * (1.0 + 1e-9))
      gates.push_back({"deflection_beyond_function", "contact " + contact.name + " deflected " + number(deflection->value / 0.0254) +
                                                         " in, beyond its force-deflection function's last point at " +
                                                         number(last_point / 0.0254) + " in, where the force is held"});
  }
  for (const std::string& name : injury_channels) {
    const Channel* channel = results.find_channel(name);
    if (!channel || results.time.size() < 2) continue;
    Signal curve{results.time, channel->values};
    const double g_per_unit = si_per_unit_or_one(channel->unit) / standard_gravity;
    for (double& value : curve.values) value *= g_per_unit;
    const HeadInjuryCriterion hic36 = injury_summary(curve).hic36;
    if (hic36.value > gate_hic_limit)
      gates.push_back({"hic_above_10000", name + " has HIC36 " + number(hic36.value) + " (" + number(hic36.t1) + " to " +
                                              number(hic36.t2) + " s)"});
  }
  // The energy balance and the quaternions' drift (core/simulate's scalars).
  const Scalar* imbalance = results.find_scalar("energy.largest_imbalance");
  const Scalar* scale = results.find_scalar("energy.balance_scale");
  if (imbalance && scale && imbalance->value > gate_energy_imbalance_limit * scale->value)
    gates.push_back({"energy_imbalance_above_1_percent",
                     "the energy changed by " + number(imbalance->value) + " J more or less than the vehicle's work, " +
                         number(100.0 * imbalance->value / scale->value) + " % of the " + number(scale->value) +
                         " J at play (" + imbalance->description + ")"});
  if (const Scalar* drift = results.find_scalar("joints.largest_quaternion_drift"); drift && drift->value > gate_quaternion_drift_limit)
    gates.push_back({"quaternion_drift_above_1_percent",
                     "a joint's quaternion left unit length by " + number(100.0 * drift->value) + " %"});
  return gates;
}

} // namespace cvs
