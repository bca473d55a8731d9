// MeshScene.h: the mesh demo's background and view of the cow (secs 15.1-15.5), which bump-mesh
// and tess-mesh share, in one place, so their probes tell the mesh from what is behind it and
// project what they draw.
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::mesh_scene {

// A dark slate grey, far from every colour of the cow's texture and the plain blue.
inline const vec3 kBackground(.18f, .2f, .24f);

// Three-quarter front view of the cow: turned 145 degrees about y and 15 about x, 5 units away.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(15, 145, 0), vec3(0, 0, -5), 30);
}

}  // namespace abinitio::kit::mesh_scene
