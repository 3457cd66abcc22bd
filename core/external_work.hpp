// The work done on the occupant by the vehicle, which the model does not hold as energy. The
// dynamics are written in the vehicle's axes (core/forward_dynamics), so each segment carries the
// vehicle's inertial force -m a_vehicle at its CG, and a deploying bag's body is held in the
// vehicle against its apparent weight m (g - a_vehicle) (core/airbag_forces). Integrated over the
// run (a CVODES quadrature, core/simulate), their work W balances the change of the energy the
// model keeps: E(t) - E(0) = W(t), E = kinetic + potential + spring + dissipated (core/outputs).
// Everything else that acts on the segments (joints, contacts, belts, the bag's gas) books its
// full work as spring or dissipated energy. Not counted: the spring that ties a free-flying bag
// to its anchor (its energy, k x^2 / 2, is below a joule at the committed cases' stiffness).
#pragma once

#include "core/model.hpp"
#include "core/outputs.hpp"
#include "core/state.hpp"

namespace cvs {

// W, the power of the vehicle's forces on the segments at state.time; needs compute_kinematics
// in place. Allocation-free.
double external_power(const Model& model, const State& state);

// The balance watched at a run's output samples: the largest |E(t) - E(0) - W(t)| and the scale
// it is judged against, the largest energy at play (the kinetic energy, |W|, the energy dissipated
// and the changes of the potential and spring energies since t = 0).
struct EnergyBalanceWatch {
  bool started = false;
  Energies first;                 // at the first sample
  double largest_imbalance = 0.0; // J
  double time_of_largest = 0.0;   // s
  double scale = 0.0;             // J
  void watch(const Energies& energies, double time);
};

} // namespace cvs
