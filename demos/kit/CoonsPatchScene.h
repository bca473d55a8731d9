// CoonsPatchScene.h: coons-patch's boundary ring and view (sec 18.1) in one place, so its probes
// rebuild the surface it draws and look where it draws it.
#pragma once
#include <algorithm>

#include "abinitio/Camera.h"

namespace abinitio::kit::coons_patch_scene {

// The boundary control points in order around the patch (CoonsPatch::FromRing): corners 0, 3, 6, 9
// on a square, the curves' inner points pushed up and down so each boundary is a different S or arch.
inline const vec3 kRing[12] = {vec3(-1, -1, 0), vec3(-.33f, -1, .6f), vec3(.33f, -1, -.3f),
                               vec3(1, -1, 0),  vec3(1, -.33f, .5f),  vec3(1, .33f, .5f),
                               vec3(1, 1, 0),   vec3(.33f, 1, -.5f),  vec3(-.33f, 1, .3f),
                               vec3(-1, 1, 0),  vec3(-1, .33f, -.4f), vec3(-1, -.33f, .4f)};

// The view: from below and in front (-55 degrees about x), 5 units away.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(std::max(1, width), std::max(1, height), vec3(-55, 0, 0), vec3(0, -.2f, -5), 30);
}

}  // namespace abinitio::kit::coons_patch_scene
