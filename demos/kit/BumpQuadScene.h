// BumpQuadScene.h: the bump-quad demo's scene (secs 14.1-14.5) — where its light starts and where its
// camera stands — in one place, so its probes look where it draws.
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::bump_quad_scene {

// Upper right, in front of the quad (which lies in z = 0 over -1..1).
inline const vec3 kLightStart(.55f, .45f, .8f);
// The camera: unrotated, 4.6 units back, a 30-degree field of view (built 1x1; Resize sizes it).
inline Camera StartCamera() { return Camera(1, 1, vec3(0, 0, 0), vec3(0, 0, -4.6f), 30); }

}  // namespace abinitio::kit::bump_quad_scene
