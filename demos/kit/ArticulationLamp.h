// ArticulationLamp.h: the articulation demo's lamp (sec 22.2) — its parts' lengths, starting joint
// angles, base placement and view — in one place, so its probes compute the joints it draws.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::lamp {

// Lengths of the parts along their own y axes: each child's joint sits at its parent's far end.
constexpr float kBaseHeight = .2f, kLower = 1.2f, kUpper = 1.f, kShade = .45f;
// Shoulder, elbow, wrist (degrees about z) at the start and after R.
inline const vec3 kStartAngles(30, -70, -40);
// Where the base stands (before its turn about y), and the camera's view.
inline const mat4 kBasePlace = Translate(0, -1, 0);
inline const mat4 kView = Translate(0, -.1f, -7.5f) * RotateX(15) * RotateY(-30);

}  // namespace abinitio::kit::lamp
