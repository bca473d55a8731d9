// ArcballMeshesScene.h: the arcball-meshes demo's scene (sec 21.8) — the view, where the three meshes
// start and the world radius of each one's arcball — in one place, so its probes compute what it draws.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::arcball_meshes_scene {

constexpr int kCount = 3;
inline const vec3 kStarts[kCount] = {{-1.1f, 0, 0}, {0, 0, 0}, {1.1f, 0, 0}};  // cow, box, ball
constexpr float kBallWorld = .55f;  // world radius of each mesh's arcball circle
inline const mat4 kView = Translate(0, 0, -6);

}  // namespace abinitio::kit::arcball_meshes_scene
