// Patch.h: what the probes of the patch demos (ch18 bezier-patch/coons-patch, ch19 tess-patch,
// teapot, bezier-lod, tess-mesh) share: the demos' 400x400 window, default patch, views and teapot,
// the mask of pixels a CPU tessellation projects to, where the Mover puts a dragged control point,
// the probes the CPU and GPU patch demos both pass, and the triangle count a demo's status reports.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"
#include "kit/PatchViews.h"

namespace abinitio::test::patches {

constexpr int kSize = 400;

inline BezierPatch DefaultPatch() {
    const float vals[] = {-.75f, -.25f, .25f, .75f};
    BezierPatch b;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) b.p[i][j] = vec3(vals[i], vals[j], i % 3 == 0 || j % 3 == 0 ? .5f : 0);
    return b;
}

// The demos' views of the default patch and of the teapot.
inline const Camera kPatchCamera(kSize, kSize, kit::patch_views::kPatchRotation,
                                 kit::patch_views::kPatchTranslation, 30);
inline const Camera kTeapotCamera(kSize, kSize, kit::patch_views::kTeapotRotation,
                                  kit::patch_views::kTeapotTranslation, 30);

inline bool IsBackground(Rgb p) { return Near(p, 242, 242, 237, 12); }
inline bool NotBackground(Rgb p) { return !IsBackground(p); }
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

// The CPU teapot as the demos place it, projected through camera; *ok is false if the asset is missing.
inline std::vector<bool> TeapotMask(const Camera &camera, bool *ok) {
    std::vector<BezierPatch> teapot;
    std::string error, file = std::string(ABINITIO_SOURCE_DIR) + "/assets/patches/teapot.bpt";
    std::vector<bool> mask(kSize * kSize, false);
    *ok = ReadBezierPatches(file, teapot, &error);
    for (BezierPatch b : teapot) {
        for (auto &row : b.p)
            for (vec3 &q : row) q = .4f * vec3(q.x - .2f, q.z - 1.575f, -q.y);
        std::vector<bool> m = Coverage(b, camera, 8);
        for (size_t k = 0; k < m.size(); k++) mask[k] = mask[k] || m[k];
    }
    return mask;
}

// How a picture covers the teapot's projection (the mask): the pixels inside the mask shrunk by 2, how
// many of them are not background, and how many pixels outside the mask grown by 2 are not background.
struct TeapotCover {
    int inside = 0, covered = 0, outside = 0;
};
inline TeapotCover CoverTeapot(const Image &image, const std::vector<bool> &mask) {
    TeapotCover c;
    c.covered = Count(image, Grow(mask, -2), true, NotBackground, &c.inside);
    c.outside = Count(image, Grow(mask, 2), false, NotBackground);
    return c;
}

// The demo's picture is shaded blue where the default patch projects and nowhere else.
inline void ExpectShadedWhereTheDefaultPatchProjects(const Image &image) {
    ASSERT_FALSE(image.Empty());
    std::vector<bool> mask = Coverage(DefaultPatch(), kPatchCamera);
    int inside = 0, stray = Count(image, Grow(mask, 2), false, IsBlue);
    int blue = Count(image, Grow(mask, -3), true, IsBlue, &inside);
    EXPECT_GT(inside, 10000) << "the patch covers a good part of the view";
    EXPECT_GT(blue, inside * 8 / 10) << "inside the projection: shaded surface (less the control mesh)";
    EXPECT_LT(stray, 20) << "surface colour outside the projected patch";
}

// Dragging control point p[1][0] of the default patch moves the demo's shaded surface where the CPU
// patch with the point where the Mover puts it projects; returns that patch.
inline BezierPatch ExpectDragMovesTheDefaultPatch(const std::string &id) {
    BezierPatch before = DefaultPatch(), after = before;
    vec2 from = ScreenPoint(before.p[1][0], kPatchCamera.fullview, kSize, kSize), to = from + vec2(-30, -90);
    after.p[1][0] = Dragged(before.p[1][0], to, kPatchCamera);
    Image image = Render(id, "", kSize, kSize, .5, DragScript(from, to));
    EXPECT_FALSE(image.Empty());
    if (image.Empty()) return after;
    std::vector<bool> was = Coverage(before, kPatchCamera), now = Coverage(after, kPatchCamera);
    // the new part of the surface (toward the dragged point) is shaded, the part it left is not
    std::vector<bool> gained(was.size()), lost(was.size());
    std::vector<bool> wasGrown = Grow(was, 3), nowGrown = Grow(now, 3), nowIn = Grow(now, -3),
                      wasIn = Grow(was, -3);
    for (size_t k = 0; k < was.size(); k++)
        gained[k] = nowIn[k] && !wasGrown[k], lost[k] = wasIn[k] && !nowGrown[k];
    int gainedTotal = 0, lostTotal = 0;
    int gainedBlue = Count(image, gained, true, IsBlue, &gainedTotal);
    int lostBlue = Count(image, lost, true, IsBlue, &lostTotal);
    EXPECT_GT(gainedTotal, 300) << "the drag should move the surface visibly";
    EXPECT_GT(gainedBlue, gainedTotal * 8 / 10);
    EXPECT_LT(lostBlue, lostTotal / 10 + 5);
    EXPECT_LT(Count(image, Grow(now, 2), false, IsBlue), 20);
    return after;
}

// The triangle count a demo's status reports (GL_PRIMITIVES_GENERATED), rendered single-sampled at
// time 0.2 after a wheel spin at 0.1 s (when wheel is not 0); -1 if the status has none.
inline long TrianglesReported(const std::string &id, const std::string &variant, float wheel = 0) {
    std::string events = wheel != 0 ? "0.1 wheel " + std::to_string(wheel) : "";
    std::string s = RenderWithStatus(id, variant, kSize, kSize, .2, events, 0).status;
    size_t at = s.find(" triangles");
    if (at == std::string::npos) return -1;
    size_t start = s.find_last_not_of("0123456789", at - 1);
    return std::stol(s.substr(start == std::string::npos ? 0 : start + 1, at));
}

}  // namespace abinitio::test::patches
