// The case's "outputs": the channels the engine writes (segment motions and accelerometers, joint
// angles, forces and torques, energies, contacts, relative orientations, potentiometers, air bags
// and prescribed motions), each with its components, channel names and unit.
#pragma once

#include "core/model.hpp"
#include "pipeline/json/json_reader.hpp"

namespace cvs {

// Appends the requests of every output of `outputs` (a JSON array) to model.outputs; `model`
// holds the rest of the case. Output names are unique; an output whose components have different
// dimensions becomes one request per run of components of one dimension, with the same name.
void read_outputs(const JsonValue& outputs, Model& model);

} // namespace cvs
