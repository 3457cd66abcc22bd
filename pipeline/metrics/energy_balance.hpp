// The energy balance of an impact from its force–deflection loop: the work the force absorbs while
// the deflection grows to its maximum, and the work it gives back during the rebound, both by the
// trapezoid rule on the curves' common samples (W = ∫ F dd; a loading curve above the unloading one
// encloses the energy dissipated, absorbed − returned).
#pragma once

#include "pipeline/signal/signal.hpp"

namespace cvs {

struct ImpactEnergy {
  double absorbed;                   // ∫ F dd from the start to the maximum deflection
  double returned;                   // −∫ F dd from the maximum deflection to the end
  double maximum_deflection;         // the largest deflection sample
  double time_of_maximum_deflection; // s, its time (the first of equal samples)
};

// Energies in the units of force × deflection (N·m = J for SI). Both curves must share their
// samples (the same times within 0.1 % of the mean step; the sampling need not be uniform). Throws
// std::invalid_argument for an empty curve, time and values of different sizes, curves of different
// lengths or times, or a non-finite value.
ImpactEnergy impact_energy(const Signal& force, const Signal& deflection);

} // namespace cvs
