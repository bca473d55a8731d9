// Geometry.h: the geometry the probes share — clip space or a perspective view to pixels, a colour as
// 0..255 channels, and the distance from a point to a segment or a triangle.
#pragma once
#include <algorithm>
#include <cmath>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/ViewPerspective.h"

namespace abinitio::test::probes {

// Window position (pixels, y up) of a clip-space point in a w x h window.
inline vec2 ToPixels(vec2 ndc, int w, int h) { return {(ndc.x + 1) / 2 * w, (ndc.y + 1) / 2 * h}; }

// Where the ch21 and ch22 demos' perspective (kit/ViewPerspective.h) after the view puts p, in a
// size x size window.
inline vec2 ViewPixel(vec3 p, const mat4 &view, int size) {
    return ScreenPoint(p, kit::ViewPerspective(1) * view, size, size);
}

// The pixel whose area holds the window position p.
inline Rgb PixelAt(const Image &image, vec2 p) { return Pixel(image, int(p.x), int(p.y)); }

// 0..255 form of a 0..1 colour.
inline Rgb ToRgb(vec3 c) {
    return {int(std::lround(255 * c.x)), int(std::lround(255 * c.y)), int(std::lround(255 * c.z))};
}

// Distance from p to the segment ab.
inline float SegmentDistance(vec2 p, vec2 a, vec2 b) {
    vec2 ab = b - a;
    float t = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-12f), 0.f, 1.f);
    return length(p - (a + t * ab));
}

// True when p is inside the triangle abc (either winding, edges included).
inline bool InTriangle(vec2 p, vec2 a, vec2 b, vec2 c) {
    float c1 = cross(b - a, p - a), c2 = cross(c - b, p - b), c3 = cross(a - c, p - c);
    return (c1 >= 0 && c2 >= 0 && c3 >= 0) || (c1 <= 0 && c2 <= 0 && c3 <= 0);
}

// Distance from p to the triangle abc (0 inside).
inline float TriangleDistance(vec2 p, vec2 a, vec2 b, vec2 c) {
    if (InTriangle(p, a, b, c)) return 0;
    return std::min({SegmentDistance(p, a, b), SegmentDistance(p, b, c), SegmentDistance(p, c, a)});
}

}  // namespace abinitio::test::probes
