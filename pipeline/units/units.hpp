// Units of a case file and of the result channels. A case declares its base units (length,
// force, time, angle); every derived quantity it holds is converted to SI once, at load time.
// Result channels are written in SI or in a named unit chosen per output request.
#pragma once

#include "core/model.hpp"

#include <string>
#include <vector>

namespace cvs {

// Physical dimensions of the quantities a case or a result channel holds.
enum class Dimension {
  dimensionless,
  length,
  force,
  time,
  angle,
  mass,                 // force * time^2 / length
  moment_of_inertia,    // force * length * time^2
  torque,               // force * length
  energy,               // force * length
  spring_linear,        // torque / angle
  spring_quadratic,     // torque / angle^2
  spring_cubic,         // torque / angle^3
  viscous,              // torque * time / angle
  angular_speed,        // angle / time
  angular_acceleration, // angle / time^2
  linear_speed,         // length / time
  acceleration,         // length / time^2
  frequency,            // 1 / time (measured data only)
  pressure,             // force / length^2
  area,                 // length^2
  volume,               // length^3
  volume_compliance,    // volume / pressure (an air bag fabric's stretch)
  linear_stiffness      // force / length (a belt's series compliance)
};

// The base units a case file declares, with the SI value of one unit of each.
struct UnitSystem {
  std::string length_name = "m", force_name = "N", time_name = "s", angle_name = "rad";
  double length = 1.0; // m per length unit
  double force = 1.0;  // N per force unit
  double time = 1.0;   // s per time unit
  double angle = 1.0;  // rad per angle unit

  // SI value of one case unit of `dimension`.
  double factor(Dimension dimension) const;
  // Torque per angle^power (the joint spring coefficients of report Table 3-6), in SI.
  double spring_coefficient(int power) const;
  // Standard gravity (9.80665 m/s^2) in the case's length/time^2, e.g. 386.0886 in/s^2.
  double standard_gravity_in_case_units() const;
  // Mass of a weight given in the case's force unit, kg (m = W / g).
  double mass_of_weight(double weight) const;
};

// Builds a unit system from unit names: length in|ft|mm|cm|m, force lb|N|kN, time s|ms,
// angle deg|rad. Throws std::invalid_argument naming the allowed units for an unknown name.
UnitSystem make_unit_system(const std::string& length, const std::string& force, const std::string& time,
                            const std::string& angle);

// One base unit by name, for a single dimension (length, force, time or angle); SI per unit.
// Throws std::invalid_argument listing the allowed names.
double base_unit_factor(Dimension dimension, const std::string& name);
std::vector<std::string> base_unit_names(Dimension dimension);

// Exact conversion constants.
inline constexpr double meters_per_inch = 0.0254;
inline constexpr double newtons_per_pound = 4.4482216152605;

// A result channel's unit: its name and the factor from SI (SI value * scale = value in unit).
struct OutputUnit {
  std::string name;
  double scale = 1.0;
};

// The dimension of one component of an output kind (e.g. segment_acceleration "x" is an
// acceleration, energy "total" an energy, contact "force" a force and "deflection" a length,
// potentiometers "phi" an angle and "radius" a length).
Dimension output_dimension(OutputRequest::Kind kind, const std::string& component);

// Unit names allowed for a dimension of a result channel; the first is the SI one.
std::vector<std::string> output_unit_names(Dimension dimension);

// Resolves a requested unit name ("SI" or one of output_unit_names) for a component of a kind.
// "SI" resolves to the SI unit's own name (e.g. "m/s^2") with scale 1.
// Throws std::invalid_argument listing the allowed names.
OutputUnit output_unit(OutputRequest::Kind kind, const std::string& component, const std::string& unit_name);

} // namespace cvs
