// ArcballScene.h: the arcball demo's scene (secs 21.6-21.7) — view, the cow's starting orientation,
// axis length and ball size — in one place, so its probes compute what it draws.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::arcball_scene {

constexpr float kAxisLength = 1.25f;  // object units: the tips stand clear of the cow
constexpr float kBallFraction = .4f;  // ball radius as a fraction of min(width, height)
inline const mat4 kView = Translate(0, 0, -5.5f);
// The starting orientation: a three-quarter view of the cow from slightly above.
inline const mat4 kStart = RotateX(15) * RotateY(145);

}  // namespace abinitio::kit::arcball_scene
