// KeyframesKeys.h: the keyframes demo's keys, the object point it marks and its view (secs 22.4,
// 22.6) in one place, so that its probes interpolate the frames it draws.
#pragma once
#include "abinitio/Quaternion.h"

namespace abinitio::kit::keyframes_keys {

constexpr int kKeys = 4;
inline const vec3 kNose(0, 0, 1.3f);  // object point marked green
inline const mat4 kView = Translate(0, 0, -7) * RotateX(15);

// The keys, one per second: positions around a loop, scales, orientations (axis, degrees).
inline Frame KeyFrame(int i) {
    const vec3 positions[kKeys] = {{-1.3f, -.6f, 0}, {-.4f, .8f, -.5f}, {1.3f, .4f, 0}, {.5f, -.8f, .6f}};
    const float scales[kKeys] = {.45f, .6f, .4f, .55f};
    const vec3 axes[kKeys] = {{0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}};
    const float degrees[kKeys] = {-30, 120, 200, 60};
    return Frame(positions[i], scales[i], Quaternion(axes[i], Radians(degrees[i])));
}

}  // namespace abinitio::kit::keyframes_keys
