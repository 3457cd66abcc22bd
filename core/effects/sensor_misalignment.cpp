// sensor_misalignment: an accelerometer mounted with its axes rotated against the segment's (report
// Section 4.2.3: the chest accelerometer sat pitched 6 deg in the pin-spine tests, which run 8
// models). The sensor axes become D(yaw, pitch, roll) times the nominal ones (CVS yaw-pitch-roll,
// core/rotation.hpp), so each reported component mixes the segment's.
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

void enable_misalignment(Model& model, int output, const EffectParameters& parameters) {
  OutputRequest& request = model.outputs[output];
  request.sensor_axes = ypr_matrix(parameters[0], parameters[1], parameters[2]) * request.sensor_axes;
}

} // namespace

EffectDescriptor sensor_misalignment_effect() {
  return {"sensor_misalignment",
          "An accelerometer whose axes are rotated against the axes the model reads it in: its components "
          "mix (for a pitch, x and z), most visibly where one component is large.",
          "Report Section 4.2.3 (chest accelerometer pitched 6 deg, run 8); CVS yaw-pitch-roll (ATB DRCYPR).",
          EffectTarget::accelerometer,
          {{"yaw", "angle", "rotation about the sensor z axis", 0.0, -20.0 * degree, 20.0 * degree, false, false},
           {"pitch", "angle", "rotation about the sensor y axis", 0.0, -20.0 * degree, 20.0 * degree, true, false},
           {"roll", "angle", "rotation about the sensor x axis", 0.0, -20.0 * degree, 20.0 * degree, false, false}},
          attaches_to_any,
          enable_misalignment,
          true};
}

} // namespace cvs
