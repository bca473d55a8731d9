// FacetedCubeScene.h: the faceted-cube demo's starting view, cube size and light (secs 9.1-9.4) in
// one place, so its probes compute the shades it draws.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::faceted_cube_scene {

// The Camera's starting rotation (degrees about x, y, z), translation and field of view: cube-persp's.
inline const vec3 kCameraRotation(15, -30, 0), kCameraTranslation(0, 0, -1);
constexpr float kFov = 30;
constexpr float kCubeSize = .05f;  // the cube's scale (its stretch along z starts the same)
// Direction to the infinitely distant light, eye space (the shader's lightVec).
inline const vec3 kLightVec(.7f, .4f, -.2f);

}  // namespace abinitio::kit::faceted_cube_scene
