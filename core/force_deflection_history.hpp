// Loading, unloading and reloading memory of one contact (report Section 3 R and G factors;
// ATB UPDATE_FRC_DEF_CURVE, DEF_NEW_QUADRATIC, DEF_NEW_CUBIC, UPDATE_TAB).
//
// Deflection axis, from the contact's last new maximum d_ref downward:
//   d >= d_ref          the loading curve F(d)
//   d_c <= d < d_ref    the reloading cubic (a Hermite cubic joining the quadratic to F at d_ref)
//   d_G < d < d_c       the unloading quadratic y = a1 x + a2 x^2, x = d - d_G
//   d <= d_G            no force
// accept_step() moves these points once per accepted integrator step; contact_force() only reads.
// The inertial spike and the rate-dependent forms (FUNC_RATE_DEP) are not modelled here.
#pragma once

#include "core/force_function.hpp"

#include <array>

namespace cvs {

struct ForceDeflectionHistory {
  // How the current unloading quadratic was obtained (DEF_NEW_QUADRATIC).
  enum class Unloading {
    loading_curve,  // R = 1: unloading follows the loading curve, nothing is remembered
    energy_matched, // the quadratic returns R * AREA exactly
    zero_slope,     // a1 < 0 clamped to 0: zero slope at d_G, returns Y2 * delta / 3
    straight_line,  // a2 < 0: straight line to (d_G, 0), returns Y2 * delta / 2
    vertical        // delta = 0 (G = 1): the force drops to zero at once, returns nothing
  };

  double d_last = 0.0; // deflection at the last accepted step (clamped at 0, as ATB does)
  double d_ref = 0.0;  // deflection of the last new maximum; 0 while R = 1 (loading curve)
  double d_max = 0.0;  // largest deflection ever accepted (information only)
  double d_g = 0.0;    // d_G = D0 + G (d_ref - D0): where the unloading force reaches zero
  double d_c = 0.0;    // lower end of the reloading cubic = upper end of the quadratic
  double d_c0 = 0.0;   // origin of the cubic's polynomial (where it was built)
  double d_top = 0.0;  // where the current quadratic was built; there it equals y2
  double y2 = 0.0;     // Y2: force at d_top
  double area = 0.0;   // AREA: loading energy the current quadratic was sized on
  double r = 1.0;      // R requested at the last new maximum (R(d_ref)); kept on reloading
  double g = 0.0;      // G at the last new maximum; kept on reloading
  double a1 = 0.0, a2 = 0.0;      // quadratic y = a1 x + a2 x^2, x = d - d_g
  std::array<double, 4> cubic{};  // y = c0 + c1 u + c2 u^2 + c3 u^3, u = d - d_c0
  Unloading unloading = Unloading::loading_curve;
  bool cubic_is_line = false;     // the Hermite cubic dipped below zero: straight line used
  // Energy the quadratic returns / AREA: differs from r after a fallback (the report: such
  // inputs silently change R). Callers should warn when it differs from r.
  double obtained_r = 1.0;
  // The last accepted step took d up through d_G (d > d_G, d_last <= d_G): ATB flags this for a
  // contact impulse (IMPULS) when the friction function's D3 != 0.
  bool rose_through_d_g = false;
};

// Contact force at `deflection` from the loading curve and the history, never negative; 0 for
// deflection <= 0. Pure and allocation-free: for the integrator's right-hand side.
double contact_force(const ForceFunction& loading, const ForceDeflectionHistory& history, double deflection);

// d(contact_force)/d(deflection) on the branch that contact_force uses (0 where it clamps).
double contact_force_slope(const ForceFunction& loading, const ForceDeflectionHistory& history,
                           double deflection);

// Updates the history after an accepted step ending at `deflection` (ATB UPDATE_FRC_DEF_CURVE).
// r_function and g_function may be null: R = 1 (elastic) and G = 0.
void accept_step(ForceDeflectionHistory& history, const ForceFunction& loading,
                 const ForceFunction* r_function, const ForceFunction* g_function, double deflection);

// Energy the current unloading quadratic returns from d_top down to d_G: a1 D^2/2 + a2 D^3/3
// with D = d_top - d_G (AREA itself while unloading follows the loading curve).
double unloading_energy_returned(const ForceDeflectionHistory& history);

// The branches alone, for tests and diagnostics (no clamping, any argument).
double unloading_quadratic(const ForceDeflectionHistory& history, double deflection);
double reloading_cubic(const ForceDeflectionHistory& history, double deflection);

} // namespace cvs
