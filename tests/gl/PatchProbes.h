// PatchProbes.h: what the probes of the patch demos (ch18 bezier-patch/coons-patch, ch19 tess-patch,
// teapot, bezier-lod) share: the demos' 400x400 window and default patch, the mask of pixels a CPU
// tessellation projects to, and where the Mover puts a dragged control point.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"

namespace abinitio::test::patches {

constexpr int kSize = 400;

inline BezierPatch DefaultPatch() {
    const float vals[] = {-.75f, -.25f, .25f, .75f};
    BezierPatch b;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) b.p[i][j] = vec3(vals[i], vals[j], i % 3 == 0 || j % 3 == 0 ? .5f : 0);
    return b;
}

inline bool IsBackground(Rgb p) { return Near(p, 242, 242, 237, 12); }
// The blue shaded surface (any brightness): blue well above red.
inline bool IsBlue(Rgb p) { return p.b > p.r + 40 && p.b > 60; }

// Pixels covered by the projected triangles (points and triangles in world space).
inline std::vector<bool> Rasterize(const std::vector<vec3> &points, const std::vector<int3> &triangles,
                                   const Camera &camera) {
    std::vector<bool> mask(kSize * kSize, false);
    std::vector<vec2> s(points.size());
    for (size_t k = 0; k < points.size(); k++) s[k] = ScreenPoint(points[k], camera.fullview, kSize, kSize);
    auto edge = [](vec2 p, vec2 q, vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    for (const int3 &t : triangles) {
        vec2 a = s[t.i1], b = s[t.i2], c = s[t.i3];
        int x0 = std::max(0, int(std::min({a.x, b.x, c.x}))),
            x1 = std::min(kSize - 1, int(std::max({a.x, b.x, c.x})) + 1);
        int y0 = std::max(0, int(std::min({a.y, b.y, c.y}))),
            y1 = std::min(kSize - 1, int(std::max({a.y, b.y, c.y})) + 1);
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++) {
                vec2 q(x + .5f, y + .5f);
                float e1 = edge(a, b, q), e2 = edge(b, c, q), e3 = edge(c, a, q);
                if ((e1 >= 0 && e2 >= 0 && e3 >= 0) || (e1 <= 0 && e2 <= 0 && e3 <= 0))
                    mask[y * kSize + x] = true;
            }
    }
    return mask;
}

// Pixels covered by the projection of a surface's CPU tessellation (res x res quads): a BezierPatch
// or a CoonsPatch.
template <typename Surface>
std::vector<bool> Coverage(const Surface &patch, const Camera &camera, int res = 32) {
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    patch.Tessellate(res, points, normals, &triangles);
    return Rasterize(points, triangles, camera);
}

// The mask grown (d > 0) or shrunk (d < 0) by |d| pixels.
inline std::vector<bool> Grow(const std::vector<bool> &mask, int d) {
    std::vector<bool> r(mask.size());
    int a = std::abs(d);
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            bool any = false, all = true;
            for (int dy = -a; dy <= a; dy++)
                for (int dx = -a; dx <= a; dx++) {
                    int u = std::clamp(x + dx, 0, kSize - 1), v = std::clamp(y + dy, 0, kSize - 1);
                    any |= mask[v * kSize + u], all &= mask[v * kSize + u];
                }
            r[y * kSize + x] = d > 0 ? any : all;
        }
    return r;
}

// How many pixels inside (or outside) the mask pass the test, and how many pixels that is in all.
template <typename F>
int Count(const Image &image, const std::vector<bool> &mask, bool inside, F test, int *total = nullptr) {
    int n = 0, all = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++)
            if (mask[y * kSize + x] == inside) all++, n += test(Pixel(image, x, y));
    if (total) *total = all;
    return n;
}

// Where the Mover puts p when the mouse drags it from its projection to pixel `to`.
inline vec3 Dragged(vec3 p, vec2 to, const Camera &camera) {
    vec3 q = p;
    Mover m;
    vec2 from = ScreenPoint(p, camera.fullview, kSize, kSize);
    m.Down(&q, from.x, from.y, camera.modelview, camera.persp, kSize, kSize);
    for (int i = 1; i <= 4; i++) {
        vec2 r = lerp(from, to, i / 4.f);
        m.Drag(r.x, r.y, camera.modelview, camera.persp, kSize, kSize);
    }
    return q;
}

}  // namespace abinitio::test::patches
