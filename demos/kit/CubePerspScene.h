// CubePerspScene.h: cube-persp's starting view (sec 7.6, figures 7-11 and 7-12) — rotation,
// translation, field of view, cube size and drag rate — in one place, so its probes can undo the
// start rotation with a drag and predict the sizes it draws.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::cube_persp_scene {

// Degrees about the Y axis (.x) and the X axis (.y): RotateY(-30) * RotateX(15), three faces show.
inline const vec2 kStartRotation(-30, 15);
// Away from the eye, clear of the near plane.
inline const vec3 kStartTranslation(0, 0, -1);
constexpr float kFieldOfView = 30;  // degrees, vertical
constexpr float kCubeSize = .05f;   // the cube's scale (its stretch along z starts the same)
constexpr float kRotSpeed = .3f;    // degrees of rotation per pixel dragged

}  // namespace abinitio::kit::cube_persp_scene
