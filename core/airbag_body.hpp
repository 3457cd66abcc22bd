// The rigid body that carries a full air bag (ATB's bag, integrated with the occupant; report
// L102): a segment free to the reference whose CG is the bag's centre and whose axes are the
// bag's, placed where the full bag starts (an inflating bag: its full size out from the
// deployment point). Its mass is the fabric's and the gas's (ATB: CMASS (m_in - m_out + XBM) / g,
// here constant: the gas the supply holds, the supply being spent when the bag is full); its
// moments are the gas's as a solid ellipsoid, m (b^2 + c^2) / 5, and the fabric's as a thin shell,
// 5/3 of that per unit mass (a sphere's 2/3 m r^2).
#pragma once

#include "core/model.hpp"

namespace cvs {

// The gas a bag holds when full, kg: an inflating bag's supply (p0 V0 / (R T0)), a pre-inflated
// bag's air at 293.15 K and its initial absolute pressure.
double airbag_gas_mass(const Airbag& bag);

// Appends the body of model.airbags[b] (segment "<bag>_body", free joint "<bag>_free", its
// initial state) and sets the bag's body_segment. Call before finalize_model.
void add_airbag_body(Model& model, int b);

} // namespace cvs
