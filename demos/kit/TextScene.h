// TextScene.h: the text demo's layout, cube, curve and view (secs 17.2-17.4) in one place, so its
// probes look for each line, label and character where it draws them.
#pragma once
#include <algorithm>

#include "abinitio/Bezier.h"
#include "abinitio/Camera.h"

namespace abinitio::kit::text_scene {

// The lines of the default variant: font (false: Open Sans, true: Hack), size, text; laid from the
// top down, kLineLeft pixels from the left, the first kLineTop pixels below the top.
struct TextLine {
    bool mono;
    float size;
    const char *text;
};
inline const TextLine kLines[] = {{false, 14, "Open Sans 14: text at a pixel"},
                                  {false, 20, "Open Sans 20: Bézier"},
                                  {false, 28, "Open Sans 28"},
                                  {false, 40, "Sans 40"},
                                  {true, 16, "Hack 16: monospace"},
                                  {true, 24, "Hack 24 {}"}};
constexpr float kLineLeft = 12, kLineTop = 10;

// The labelled cube of the default variant at this time: centred at (.7, -.7, 0), half-size .45,
// turning 40 degrees a second about y.
inline mat4 CubeModel(double time) {
    return Translate(.7f, -.7f, 0) * RotateY(40 * float(time)) * RotateX(20) * Scale(.45f);
}

// The S-curve of the curve variants (an inflection halfway) in the z = 0 plane.
inline const Bezier kCurve(vec3(-1.4f, -.4f, 0), vec3(-.6f, 1.5f, 0), vec3(.6f, -1.5f, 0),
                           vec3(1.4f, .4f, 0));

// The view: unrotated, 6 units back, a 30-degree field of view.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(std::max(1, width), std::max(1, height), vec3(0, 0, 0), vec3(0, 0, -6), 30);
}

}  // namespace abinitio::kit::text_scene
