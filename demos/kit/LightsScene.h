// LightsScene.h: the lights demo's scene (sec 11.5) — the exercise's light, the bonus's coloured
// lights and the camera — in one place, so its probes look where it draws.
#pragma once
#include <algorithm>

#include "abinitio/Camera.h"

namespace abinitio::kit::lights_scene {

// The exercise's default light (sec 11.5), white, drawn as a red disk as in the book.
inline const vec3 kLightSource(1.7f, 1.1f, 1.3f);
// The bonus's coloured lights: red upper right, green upper left, blue below, all in front.
inline const vec3 kColoredLightPlaces[3] = {{1.7f, 1.1f, 1.3f}, {-1.7f, 1.1f, 1.3f}, {0, -1.8f, 1.3f}};
// The camera: unrotated, 9 units back, a 30-degree field of view (built 1x1; Resize sizes it).
inline Camera StartCamera() { return Camera(1, 1, vec3(0, 0, 0), vec3(0, 0, -9), 30); }
// The magnifier variant's blocks (pixels a side) and its display's side for a window: about three
// eighths of the smaller side, in whole blocks.
constexpr int kMagnifierBlock = 8;
inline int MagnifierSide(int width, int height) {
    return std::max(kMagnifierBlock, (std::min(width, height) * 3 / 8) / kMagnifierBlock * kMagnifierBlock);
}

}  // namespace abinitio::kit::lights_scene
