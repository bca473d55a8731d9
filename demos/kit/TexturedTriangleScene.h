// TexturedTriangleScene.h: textured-triangle's triangle, uvs and first view (sec 12.2, figures
// 12-2 and 12-3) in one place, so its probes look where it maps the texture.
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::textured_triangle_scene {

// The book's triangle and its uvs, and the variants' changes (changed-shape, changed-uvs).
inline const vec3 kBookPoints[] = {{-.4f, -.5f, 0}, {-.1f, .8f, 0}, {.6f, -.5f, 0}};
inline const vec3 kMovedPoints[] = {{-.4f, -.5f, 0}, {.5f, .8f, 0}, {.6f, -.5f, 0}};
inline const vec2 kBookUvs[] = {{0, 0}, {0, 1}, {1, 1}};
inline const vec2 kChangedUvs[] = {{0, 1}, {1, 1}, {1, 0}};

// The first view: unrotated, 3 units back, a little left and down, a 30-degree field of view.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(0, 0, 0), vec3(-.1f, -.15f, -3), 30);
}

}  // namespace abinitio::kit::textured_triangle_scene
