// BezierCurveScene.h: the bezier-curve demo's curves, its dot's motion and its camera's distance
// (sec 16.8) in one place, so its probes compute what it draws.
#pragma once
#include <cmath>

#include "abinitio/Bezier.h"

namespace abinitio::kit::bezier_curve_scene {

// One curve (default and frenet variants): a 3-D S-less arch, leaning in depth.
inline const Bezier kSingle(vec3(-1.2f, -.6f, 0), vec3(-.6f, .9f, .3f), vec3(.7f, .8f, -.3f),
                            vec3(1.1f, -.5f, 0));
// Two curves (c2 variant): the second's first two inner points follow from JoinC2 at Init.
inline const Bezier kFirstOfTwo(vec3(-1.3f, -.3f, 0), vec3(-1, .6f, 0), vec3(-.4f, .45f, 0), vec3(0, 0, 0));
inline const vec3 kLastOfTwo(1.3f, .2f, 0);
// The camera's translation: the curves seen unrotated from 6 units away.
inline const vec3 kCameraTranslation(0, 0, -6);

// Where the moving dot is, 0..1, at time seconds: back and forth, 2 s each way, easing at the ends.
inline float DotParameter(double time) { return float(.5 - .5 * std::cos(3.14159265358979 * time / 2)); }

}  // namespace abinitio::kit::bezier_curve_scene
