// WireframeScene.h: the wireframe demo's torus and camera (sec 20.2) in one place, so its probes
// project the edges it draws.
#pragma once
#include <vector>

#include "abinitio/Camera.h"
#include "kit/Torus.h"

namespace abinitio::kit::wireframe_scene {

// The torus: 24 segments round, 12 round the tube, radii 1 and .4.
inline void WireframeTorus(std::vector<vec3> &points, std::vector<vec3> &normals,
                           std::vector<int3> &triangles) {
    Torus(24, 12, 1, .4f, points, normals, triangles);
}
// The camera: turned 35 degrees about x and 20 about y, 6 units back.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(35, 20, 0), vec3(0, 0, -6), 30);
}

}  // namespace abinitio::kit::wireframe_scene
