// NumbersScene.h: the numbers demo's views (sec 12.7) in one place, so its probes look for each
// label where it draws it.
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::numbers_scene {

// The half face (sized to +/-1) head on, 4 units away.
inline Camera FaceCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(0, 0, 0), vec3(0, 0, -4), 30);
}
// The cube variant: turned 20 degrees about x and -30 about y, 8 units away.
inline Camera CubeCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(20, -30, 0), vec3(0, 0, -8), 30);
}

}  // namespace abinitio::kit::numbers_scene
