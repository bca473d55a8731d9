// SmoothFaceScene.h: where the smooth-face demo's camera stands (sec 10.2), in one place, so its
// probes look where it draws the face.
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::smooth_face_scene {

// Head on, turned 20 degrees about y (figures 10-3, 10-7), 5 units away: the face spans +/-1.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(0, 20, 0), vec3(0, 0, -5), 30);
}

}  // namespace abinitio::kit::smooth_face_scene
