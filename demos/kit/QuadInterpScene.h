// QuadInterpScene.h: quad-interp's view (sec 20.3) in one place, so its probes project the
// quadrilaterals it draws.
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::quad_interp_scene {

// Head on, 7.5 units back, a 30-degree field of view.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(0, 0, 0), vec3(0, 0, -7.5f), 30);
}

}  // namespace abinitio::kit::quad_interp_scene
