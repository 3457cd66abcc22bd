#include "core/force_deflection_history.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

using History = ForceDeflectionHistory;

double quadratic_slope(const History& h, double deflection) {
  return h.a1 + 2.0 * h.a2 * (deflection - h.d_g);
}

double cubic_slope(const History& h, double deflection) {
  const double u = deflection - h.d_c0;
  return h.cubic[1] + u * (2.0 * h.cubic[2] + 3.0 * u * h.cubic[3]);
}

// Integral of the quadratic over x in [0, x1].
double quadratic_integral(const History& h, double x1) {
  return x1 * x1 * (h.a1 / 2.0 + x1 * h.a2 / 3.0);
}

// Integral of the cubic over u in [0, u1].
double cubic_integral(const History& h, double u1) {
  const auto& c = h.cubic;
  return u1 * (c[0] + u1 * (c[1] / 2.0 + u1 * (c[2] / 3.0 + u1 * c[3] / 4.0)));
}

// R = 1: unloading follows the loading curve; the memory is cleared (DEF_NEW_QUADRATIC sets
// d_G, d_c, d_ref and the coefficients to 0), so every later step re-evaluates R.
void follow_loading_curve(History& h, const ForceFunction& loading, double d) {
  h.d_g = h.d_c = h.d_c0 = h.d_ref = 0.0;
  h.a1 = h.a2 = 0.0;
  h.cubic = {};
  h.cubic_is_line = false;
  h.r = h.obtained_r = 1.0;
  h.unloading = History::Unloading::loading_curve;
  // Not used by the force; kept so that unloading_energy_returned() means something.
  h.d_top = d;
  h.y2 = evaluate(loading, d);
  h.area = integral(loading, loading.start, d);
}

// DEF_NEW_QUADRATIC: d > d_c, either reloading along the cubic (d <= d_ref) or a new maximum.
void new_quadratic(History& h, const ForceFunction& loading, const ForceFunction* r_function,
                   const ForceFunction* g_function, double d) {
  if (d <= h.d_ref) {
    // Reloading between d_c and d_ref: Y2 = the cubic's value, AREA = the quadratic's integral
    // from d_G to d_c plus the cubic's from d_c to d. R, G and d_G are kept (the notes, and ATB
    // literally: the quadratic used is the current one, rebuilt on every accepted step).
    h.y2 = reloading_cubic(h, d);
    h.area = quadratic_integral(h, h.d_c - h.d_g) + cubic_integral(h, d - h.d_c0) -
             cubic_integral(h, h.d_c - h.d_c0);
  } else {
    // New maximum: R = R(d) (default 1), G = G(d) (default 0), d_G = D0 + G (d - D0),
    // Y2 = F(d), AREA = integral of F from D0 to d (notes 2.3).
    const double r = r_function ? evaluate(*r_function, d) : 1.0;
    if (r == 1.0) { // exact test, as ATB's RLAST .EQ. 1
      follow_loading_curve(h, loading, d);
      return;
    }
    h.r = r;
    h.g = g_function ? evaluate(*g_function, d) : 0.0;
    h.d_g = loading.start + h.g * (d - loading.start);
    h.y2 = evaluate(loading, d);
    h.area = integral(loading, loading.start, d);
    h.d_ref = d;
  }
  h.d_c = h.d_top = d;

  // Unloading quadratic on [d_G, d]: y(delta) = Y2 and its integral = E = R AREA when
  // Y2 delta / 3 <= E <= Y2 delta / 2; otherwise clamped (notes 2.3, DEF_NEW_QUADRATIC).
  const double delta = d - h.d_g;
  if (!(delta > 0.0)) {
    // G >= 1 leaves nothing to unload along (ATB would divide by zero): the force drops at once.
    h.a1 = h.a2 = 0.0;
    h.unloading = History::Unloading::vertical;
  } else {
    const double energy = h.r * h.area;
    h.unloading = History::Unloading::energy_matched;
    h.a1 = 2.0 / delta * (3.0 * energy / delta - h.y2);
    if (h.a1 < 0.0) {
      h.a1 = 0.0;
      h.unloading = History::Unloading::zero_slope;
    }
    h.a2 = (h.y2 / delta - h.a1) / delta;
    if (h.a2 < 0.0) {
      h.a1 = h.y2 / delta;
      h.a2 = 0.0;
      h.unloading = History::Unloading::straight_line;
    }
  }
  h.obtained_r = h.area > 0.0 ? unloading_energy_returned(h) / h.area : h.r;
}

// DEF_NEW_CUBIC: d < d_c. Hermite cubic from x1 = max(d, d_G) to d_ref matching the quadratic's
// value and slope at x1 and the loading curve's at d_ref; a straight line between the same
// end values if the cubic has an interior stationary point with a negative value.
void new_cubic(History& h, const ForceFunction& loading, double d) {
  const double x1 = std::max(d, h.d_g), x2 = h.d_ref;
  h.d_c = h.d_c0 = x1;
  const double dx = x2 - x1;
  const double y1 = unloading_quadratic(h, x1), y1p = quadratic_slope(h, x1);
  const double y2 = evaluate(loading, x2), y2p = slope(loading, x2);
  h.cubic_is_line = false;
  if (!(dx > 0.0)) { // d_G = d_ref (G = 1): no interval to reload along
    h.cubic = {y2, 0.0, 0.0, 0.0};
    return;
  }
  const double r13 = (y2 - y1 - y1p * dx) / (dx * dx);
  const double r23 = (y2p - y1p) / dx;
  const double c2 = 3.0 * r13 - r23, c3 = (r23 - 2.0 * r13) / dx;
  h.cubic = {y1, y1p, c2, c3};

  // Stationary points of the cubic: roots of c1 + 2 c2 u + 3 c3 u^2 inside (0, dx).
  double roots[2];
  int count = 0;
  if (c3 != 0.0) {
    const double disc = c2 * c2 - 3.0 * c3 * y1p;
    if (disc >= 0.0) {
      const double s = std::sqrt(disc);
      roots[count++] = (-c2 + s) / (3.0 * c3);
      roots[count++] = (-c2 - s) / (3.0 * c3);
    }
  } else if (c2 != 0.0) {
    roots[count++] = -0.5 * y1p / c2;
  }
  for (int i = 0; i < count; ++i) {
    const double u = roots[i];
    if (u > 0.0 && u < dx && y1 + u * (y1p + u * (c2 + u * c3)) < 0.0) {
      h.cubic = {y1, (y2 - y1) / dx, 0.0, 0.0};
      h.cubic_is_line = true;
      return;
    }
  }
}

} // namespace

double unloading_quadratic(const ForceDeflectionHistory& h, double deflection) {
  const double x = deflection - h.d_g;
  return x * (h.a1 + x * h.a2);
}

double reloading_cubic(const ForceDeflectionHistory& h, double deflection) {
  const double u = deflection - h.d_c0;
  const auto& c = h.cubic;
  return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
}

// Branches (notes 2.3, FRCDFL not read): loading for d >= d_ref, cubic on [d_c, d_ref),
// quadratic on (d_G, d_c), zero below. The notes put the cubic on [d_c0, d_ref]; after a
// reload d_c moves above d_c0 and the new quadratic, which is what the next unloading step
// starts its cubic from, must hold on (d_G, d_c) for the force to stay continuous.
double contact_force(const ForceFunction& loading, const ForceDeflectionHistory& h, double deflection) {
  if (!(deflection > 0.0)) return 0.0;
  double force;
  if (deflection >= h.d_ref) force = evaluate(loading, deflection);
  else if (deflection >= h.d_c) force = reloading_cubic(h, deflection);
  else if (deflection > h.d_g) force = unloading_quadratic(h, deflection);
  else return 0.0;
  // A contact only pushes: a negative value (e.g. a table extrapolated below its first point)
  // gives no force. This is the engine's reading; the notes do not say.
  return std::max(force, 0.0);
}

double contact_force_slope(const ForceFunction& loading, const ForceDeflectionHistory& h, double deflection) {
  if (!(deflection > 0.0)) return 0.0;
  double force, rate;
  if (deflection >= h.d_ref) {
    force = evaluate(loading, deflection);
    rate = slope(loading, deflection);
  } else if (deflection >= h.d_c) {
    force = reloading_cubic(h, deflection);
    rate = cubic_slope(h, deflection);
  } else if (deflection > h.d_g) {
    force = unloading_quadratic(h, deflection);
    rate = quadratic_slope(h, deflection);
  } else {
    return 0.0;
  }
  return force < 0.0 ? 0.0 : rate;
}

void accept_step(ForceDeflectionHistory& h, const ForceFunction& loading, const ForceFunction* r_function,
                 const ForceFunction* g_function, double deflection) {
  const double d = std::max(deflection, 0.0); // UPDATE_FRC_DEF_CURVE clamps d at 0
  h.rose_through_d_g = false;
  if (d == h.d_last) return;
  const double d_g_before = h.d_g, d_last = h.d_last;
  if (d < h.d_c) new_cubic(h, loading, d);
  else if (d > h.d_c) new_quadratic(h, loading, r_function, g_function, d);
  h.d_last = d;
  h.d_max = std::max(h.d_max, d);
  // UPDATE_FRC_DEF_CURVE compares with d_G from before the update.
  h.rose_through_d_g = d > d_g_before && d_last <= d_g_before;
}

double unloading_energy_returned(const ForceDeflectionHistory& h) {
  if (h.unloading == ForceDeflectionHistory::Unloading::loading_curve) return h.area;
  return quadratic_integral(h, h.d_top - h.d_g);
}

} // namespace cvs
