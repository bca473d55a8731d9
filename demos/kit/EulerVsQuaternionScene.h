// EulerVsQuaternionScene.h: euler-vs-quaternion's two views (seen through kit/ViewPerspective.h)
// and the Euler interpolation (sec 21.4, figures 21-1 and 21-10) in one place, so its probes find each axis
// tip where the demo draws it.
#pragma once
#include <cmath>

#include "abinitio/VecMat.h"
#include "kit/ViewPerspective.h"

namespace abinitio::kit::euler_vs_quaternion_scene {

// The slerp's fixed axis: the second key is a 120-degree turn about (1, 1, 1).
inline const vec3 kAxis = normalize(vec3(1, 1, 1));
// The oblique view, 47 degrees off the fixed axis, and the side view: from the middle of the
// quaternion's sweep (direction (1, 1, -2)) with the fixed axis up, so the circle its tips sweep
// (at height 1/sqrt(3) up that axis) is seen edge-on. Each looks at the middle of its picture.
inline const mat4 kOblique =
    LookAt(vec3(.1f, .15f, 0) + 4.5f * normalize(vec3(-.3f, .9f, 2.2f)), vec3(.1f, .15f, 0));
// The side view's eye is in the circle's plane, or perspective would open the line into an ellipse.
inline const mat4 kSide =
    LookAt(kAxis / std::sqrt(3.f) + 3.6f * normalize(vec3(1, 1, -2)), .25f * kAxis, kAxis);

// Linear Euler angles: s of the way to 90 about z, then s of the way to 90 about y.
inline mat4 EulerAt(float s) { return RotateY(90 * s) * RotateZ(90 * s); }

}  // namespace abinitio::kit::euler_vs_quaternion_scene
