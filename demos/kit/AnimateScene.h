// AnimateScene.h: the animate demo's view and floor (secs 22.1, 22.5) in one place, so its probes
// find where the ball meets the floor.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::animate_scene {

// The view: the scene 6.5 units in front of the eye, a little below it (perspective: 30 degrees).
inline const mat4 kView = Translate(0, -.2f, -6.5f);
constexpr float kFloor = -1.f;  // the floor's top, world y; the ball's bottom rests on it at contact

}  // namespace abinitio::kit::animate_scene
