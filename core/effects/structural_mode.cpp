// structural_mode: a flexible mode of a segment seen by the accelerometers on it (report Section
// 4.1.2: the head/neck pendulum's ~100 Hz ringing, its arm bending under the impact). Each sensor
// axis carries a base-excited single-degree-of-freedom oscillator (a modal coordinate u with
// participation P): u'' + 2 zeta w u' + w^2 u = -P a(t), the sensor reads a + u''. It starts at
// its static deflection (u = -P a(0) / w^2), so a steady acceleration reads unchanged and only
// sudden changes ring. Integrated with classical RK4, 8 sub-steps per output interval and the
// rigid acceleration interpolated linearly (a textbook base-excitation model, e.g. Rao,
// Mechanical Vibrations, section 3.6).
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

void ring(const EffectParameters& parameters, const std::vector<double>& time, std::vector<Vec3>& acceleration) {
  const double omega = 2.0 * 3.14159265358979323846 * parameters[0];
  const double zeta = parameters[1];
  const double participation = parameters[2];
  const std::size_t count = std::min(time.size(), acceleration.size());
  if (count < 2) return;
  const std::vector<Vec3> rigid(acceleration.begin(), acceleration.begin() + static_cast<long>(count));
  // State (u, u') per axis; derivative at an interpolated rigid acceleration.
  Vec3 u = -participation * rigid[0] / (omega * omega), rate = Vec3::Zero();
  auto second = [&](const Vec3& a, const Vec3& x, const Vec3& v) -> Vec3 {
    return -participation * a - 2.0 * zeta * omega * v - omega * omega * x;
  };
  constexpr int substeps = 8;
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const double h = (time[k + 1] - time[k]) / substeps;
    for (int s = 0; s < substeps; ++s) {
      const double f0 = static_cast<double>(s) / substeps, f1 = static_cast<double>(s + 1) / substeps;
      const Vec3 a0 = rigid[k] + f0 * (rigid[k + 1] - rigid[k]);
      const Vec3 a1 = rigid[k] + f1 * (rigid[k + 1] - rigid[k]);
      const Vec3 am = 0.5 * (a0 + a1);
      const Vec3 k1x = rate, k1v = second(a0, u, rate);
      const Vec3 k2x = rate + 0.5 * h * k1v, k2v = second(am, u + 0.5 * h * k1x, rate + 0.5 * h * k1v);
      const Vec3 k3x = rate + 0.5 * h * k2v, k3v = second(am, u + 0.5 * h * k2x, rate + 0.5 * h * k2v);
      const Vec3 k4x = rate + h * k3v, k4v = second(a1, u + h * k3x, rate + h * k3v);
      u += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      rate += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    acceleration[k + 1] = rigid[k + 1] + second(rigid[k + 1], u, rate);
  }
}

std::string has_accelerometer(const Model& model, int segment) {
  for (const auto& output : model.outputs)
    if (output.kind == OutputRequest::Kind::accelerometer && output.segment == segment) return "";
  return "no accelerometer output on this segment sees the mode";
}

void enable_structural_mode(Model& model, int segment, const EffectParameters& parameters) {
  for (auto& output : model.outputs)
    if (output.kind == OutputRequest::Kind::accelerometer && output.segment == segment)
      output.sensor_terms.push_back({ring, parameters});
}

} // namespace

EffectDescriptor structural_mode_effect() {
  return {"structural_mode",
          "A flexible (bending) mode of a segment the rigid-body model leaves out: every accelerometer on "
          "the segment also reads the mode's response to the segment's acceleration, a damped ringing after "
          "each sudden change of load.",
          "Report Section 4.1.2 (pendulum ringing near 100 Hz); base-excited oscillator (Rao, Mechanical "
          "Vibrations, section 3.6).",
          EffectTarget::segment,
          {{"frequency", "frequency", "natural frequency of the mode", 100.0, 20.0, 1000.0, true, true},
           {"damping_ratio", "dimensionless", "fraction of critical damping", 0.05, 0.005, 0.5, true, true},
           {"participation", "dimensionless", "modal participation: ringing amplitude per unit step of acceleration",
            0.5, 0.0, 3.0, true, false}},
          has_accelerometer,
          enable_structural_mode,
          true};
}

} // namespace cvs
