// BumpMeshScene.h: where bump-mesh (exercise 15.6) puts its light at first, in one place, so its
// probes find the light's disk. Its view and background are the mesh demo's (kit/MeshScene.h).
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::bump_mesh_scene {

// The light's first place, eye space: upper left, 2 units in front of the cow.
inline const vec3 kLightEye(-.6f, .6f, -3);

}  // namespace abinitio::kit::bump_mesh_scene
