// Probes of chapter 18's demos: bezier-patch is shaded where the CPU tessellation projects (and
// nowhere else); dragging a control point moves the surface where the Mover and the CPU patch predict;
// lines draws thin lines only; subdivide shows 4 colours; teapot covers the region its patches project
// to; coons-patch is shaded out to its boundary curves. The demos' views and points are repeated here.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "PatchProbes.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"

namespace abinitio::test {
namespace {

using namespace patches;

const Camera kPatchCamera(kSize, kSize, vec3(-55, 0, 0), vec3(0, -.3f, -4.5f), 30);
const Camera kTeapotCamera(kSize, kSize, vec3(20, -30, 0), vec3(0, 0, -6), 30);
const Camera kCoonsCamera(kSize, kSize, vec3(-55, 0, 0), vec3(0, -.2f, -5), 30);
const vec3 kRing[12] = {vec3(-1, -1, 0), vec3(-.33f, -1, .6f), vec3(.33f, -1, -.3f),
                        vec3(1, -1, 0),  vec3(1, -.33f, .5f),  vec3(1, .33f, .5f),
                        vec3(1, 1, 0),   vec3(.33f, 1, -.5f),  vec3(-.33f, 1, .3f),
                        vec3(-1, 1, 0),  vec3(-1, .33f, -.4f), vec3(-1, -.33f, .4f)};

PROBE_TEST("bezier-patch", PatchIsShadedWhereItsTessellationProjects) {
    Image image = Render("bezier-patch", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<bool> mask = Coverage(DefaultPatch(), kPatchCamera);
    int inside = 0, stray = Count(image, Grow(mask, 2), false, IsBlue);
    int blue = Count(image, Grow(mask, -3), true, IsBlue, &inside);
    EXPECT_GT(inside, 10000) << "the patch covers a good part of the view";
    EXPECT_GT(blue, inside * 8 / 10) << "inside the projection: shaded surface (less the control mesh)";
    EXPECT_LT(stray, 20) << "surface colour outside the projected patch";
}

PROBE_TEST("bezier-patch", DraggingAControlPointMovesTheSurface) {
    BezierPatch before = DefaultPatch(), after = before;
    vec2 from = ScreenPoint(before.p[1][0], kPatchCamera.fullview, kSize, kSize), to = from + vec2(-30, -90);
    after.p[1][0] = Dragged(before.p[1][0], to, kPatchCamera);
    Image image = Render("bezier-patch", "", kSize, kSize, .5, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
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
    // the patch moved toward the point: the surface point nearest its influence followed it
    EXPECT_GT(dot(after.Point(1 / 3.f, 0) - before.Point(1 / 3.f, 0), after.p[1][0] - before.p[1][0]), 0);
}

PROBE_TEST("bezier-patch", LinesVariantDrawsThinLinesOnly) {
    Image image = Render("bezier-patch", "lines", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<bool> mask = Coverage(DefaultPatch(), kPatchCamera);
    int inside = 0, line = Count(image, mask, true, IsBlue, &inside);
    EXPECT_GT(line, inside / 20) << "the quads' outlines are drawn";
    EXPECT_LT(line, inside / 2) << "not filled";
    // no 5 x 5 block of line colour anywhere: the lines are thin
    int blocks = 0;
    for (int y = 0; y + 5 <= kSize; y += 2)
        for (int x = 0; x + 5 <= kSize; x += 2) {
            bool all = true;
            for (int dy = 0; dy < 5 && all; dy++)
                for (int dx = 0; dx < 5 && all; dx++) all = IsBlue(Pixel(image, x + dx, y + dy));
            blocks += all;
        }
    EXPECT_EQ(blocks, 0);
    EXPECT_LT(Count(image, Grow(mask, 2), false, IsBlue), 20);
}

PROBE_TEST("bezier-patch", SubdivideVariantShowsFourColours) {
    Image image = Render("bezier-patch", "subdivide", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    BezierPatch b = DefaultPatch();
    // the demo's colours by sub-patch a + 2b: orange, green, blue, purple; compare chromaticity
    const vec3 expected[4] = {vec3(1, .55f, .1f), vec3(.2f, .75f, .25f), vec3(.25f, .45f, .95f),
                              vec3(.65f, .3f, .85f)};
    auto chroma = [](vec3 c) { return c / (c.x + c.y + c.z); };
    for (int k = 0; k < 4; k++) {
        int a = k % 2, c = k / 2;
        int matches = 0;
        for (float s : {.15f, .3f, .4f})
            for (float t : {.15f, .3f, .4f}) {
                vec2 q = ScreenPoint(b.Point((a + s * 2) / 2, (c + t * 2) / 2), kPatchCamera.fullview, kSize,
                                     kSize);
                Rgb p = Pixel(image, int(q.x), int(q.y));
                vec3 got = chroma(vec3(float(p.r), float(p.g), float(p.b)) + vec3(1, 1, 1));
                float best = 1e9f;
                int bestK = -1;
                for (int e = 0; e < 4; e++)
                    if (length(got - chroma(expected[e])) < best)
                        best = length(got - chroma(expected[e])), bestK = e;
                matches += bestK == k && best < .12f;
            }
        EXPECT_GE(matches, 6) << "sub-patch " << k << " is not in its colour";
    }
}

PROBE_TEST("bezier-patch", TeapotCoversTheRegionItsPatchesProject) {
    std::vector<BezierPatch> teapot;
    std::string error, file = std::string(ABINITIO_SOURCE_DIR) + "/assets/patches/teapot.bpt";
    if (!ReadBezierPatches(file, teapot, &error)) GTEST_SKIP() << "teapot asset missing: " << error;
    Image image = Render("bezier-patch", "teapot", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<bool> mask(kSize * kSize, false);
    for (BezierPatch b : teapot) {
        for (auto &row : b.p)
            for (vec3 &q : row) q = .4f * vec3(q.x - .2f, q.z - 1.575f, -q.y);
        std::vector<bool> m = Coverage(b, kTeapotCamera, 8);
        for (size_t k = 0; k < m.size(); k++) mask[k] = mask[k] || m[k];
    }
    auto notBackground = [](Rgb p) { return !IsBackground(p); };
    int inside = 0, covered = Count(image, Grow(mask, -2), true, notBackground, &inside);
    EXPECT_GT(inside, kSize * kSize / 10) << "a plausible size";
    EXPECT_LT(inside, kSize * kSize / 2);
    EXPECT_GT(covered, inside * 97 / 100);
    EXPECT_LT(Count(image, Grow(mask, 2), false, notBackground), 30)
        << "teapot pixels outside its projection";
}

PROBE_TEST("coons-patch", CoonsPatchReachesItsBoundaryCurves) {
    Image image = Render("coons-patch", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    CoonsPatch coons = CoonsPatch::FromRing(kRing);
    std::vector<bool> mask = Coverage(coons, kCoonsCamera);
    auto isGold = [](Rgb p) { return p.r > p.b + 50 && p.g > p.b + 20; };
    auto isCurve = [](Rgb p) { return p.b > 150 && p.r < 90 && p.g < 150; };
    int inside = 0, gold = Count(image, Grow(mask, -4), true, isGold, &inside);
    EXPECT_GT(inside, 8000);
    EXPECT_GT(gold, inside * 8 / 10);
    EXPECT_LT(Count(image, Grow(mask, 3), false, isGold), 20) << "surface beyond the boundary";
    // along each boundary curve: the curve is drawn there and the surface begins right beside it
    for (const Bezier &c : coons.c)
        for (float t = .1f; t < .95f; t += .1f) {
            vec2 q = ScreenPoint(c.Point(t), kCoonsCamera.fullview, kSize, kSize);
            bool curve = false, surface = false;
            for (int dy = -6; dy <= 6; dy++)
                for (int dx = -6; dx <= 6; dx++) {
                    Rgb p = Pixel(image, int(q.x) + dx, int(q.y) + dy);
                    if (std::abs(dx) <= 2 && std::abs(dy) <= 2) curve |= isCurve(p);
                    surface |= isGold(p);
                }
            EXPECT_TRUE(curve) << "no boundary curve at t " << t;
            EXPECT_TRUE(surface) << "no surface beside the boundary at t " << t;
        }
}

PROBE_TEST("coons-patch", DraggingABoundaryPointReshapesTheSurface) {
    vec3 ring[12];
    std::copy(kRing, kRing + 12, ring);
    vec2 from = ScreenPoint(ring[1], kCoonsCamera.fullview, kSize, kSize), to = from + vec2(-20, -80);
    Image image = Render("coons-patch", "", kSize, kSize, .5, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    ring[1] = Dragged(kRing[1], to, kCoonsCamera);
    std::vector<bool> now = Coverage(CoonsPatch::FromRing(ring), kCoonsCamera),
                      was = Coverage(CoonsPatch::FromRing(kRing), kCoonsCamera);
    auto isGold = [](Rgb p) { return p.r > p.b + 50 && p.g > p.b + 20; };
    std::vector<bool> gained(now.size()), nowIn = Grow(now, -4), wasGrown = Grow(was, 3);
    for (size_t k = 0; k < now.size(); k++) gained[k] = nowIn[k] && !wasGrown[k];
    int total = 0, gold = Count(image, gained, true, isGold, &total);
    EXPECT_GT(total, 200);
    EXPECT_GT(gold, total * 7 / 10);
    EXPECT_LT(Count(image, Grow(now, 3), false, isGold), 20);
}

}  // namespace
}  // namespace abinitio::test
