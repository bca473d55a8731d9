// Probes of bezier-patch (sec 18.7, with secs 18.2-18.6): the patch is shaded exactly where its CPU
// tessellation projects and follows a dragged control point; the lines variant draws thin lines
// only, the subdivide variant four colours, and the teapot covers the region its patches project to.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "probes/Patch.h"

namespace abinitio::test {
namespace {

using namespace patches;

PROBE_TEST("bezier-patch", PatchIsShadedWhereItsTessellationProjects) {
    ExpectShadedWhereTheDefaultPatchProjects(Render("bezier-patch", "", kSize, kSize, 1));
}

PROBE_TEST("bezier-patch", DraggingAControlPointMovesTheSurface) {
    BezierPatch before = DefaultPatch(), after = ExpectDragMovesTheDefaultPatch("bezier-patch");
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
    bool ok = false;
    std::vector<bool> mask = TeapotMask(kTeapotCamera, &ok);
    if (!ok) GTEST_SKIP() << "teapot asset missing";
    Image image = Render("bezier-patch", "teapot", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    TeapotCover c = CoverTeapot(image, mask);
    EXPECT_GT(c.inside, kSize * kSize / 10) << "a plausible size";
    EXPECT_LT(c.inside, kSize * kSize / 2);
    EXPECT_GT(c.covered, c.inside * 97 / 100);
    EXPECT_LT(c.outside, 30) << "teapot pixels outside its projection";
}

// Where the demo's patch view puts p.
vec2 Screen(vec3 p) { return ScreenPoint(p, kPatchCamera.fullview, kSize, kSize); }

// Which sub-patch colour (orange, green, blue, purple: sub-patch a + 2b) p shows, or -1.
int SubPatchOf(Rgb p) {
    const vec3 colors[4] = {{1, .55f, .1f}, {.2f, .75f, .25f}, {.25f, .45f, .95f}, {.65f, .3f, .85f}};
    auto chroma = [](vec3 c) { return c / (c.x + c.y + c.z); };
    vec3 got = chroma(vec3(float(p.r), float(p.g), float(p.b)) + vec3(1, 1, 1));
    for (int k = 0; k < 4; k++)
        if (length(got - chroma(colors[k])) < .08f) return k;
    return -1;
}

PROBE_TEST("bezier-patch", BezierPatchSubdivideDragMovesOneSubPatchAlone) {
    vec3 q[7][7];
    DefaultPatch().Subdivide49(q);
    vec2 from = Screen(q[5][5]), to = from + vec2(0, 45);  // inside sub-patch 1 + 2 * 1 (purple)
    Image before = Render("bezier-patch", "subdivide", kSize, kSize, 1);
    Image after = Render("bezier-patch", "subdivide", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(after.Empty());
    int changed[4] = {0, 0, 0, 0}, shown[4] = {0, 0, 0, 0};
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            int k = SubPatchOf(Pixel(before, x, y));
            if (k < 0) continue;
            shown[k]++;
            changed[k] += Distance(Pixel(before, x, y), Pixel(after, x, y)) > 24;
        }
    EXPECT_GT(changed[3], 300) << "the dragged sub-patch did not move";
    for (int k = 0; k < 3; k++) {
        ASSERT_GT(shown[k], 1000) << "sub-patch " << k << " not shown";
        EXPECT_LT(changed[k], 20) << "sub-patch " << k << " moved with the other one";
    }
}

PROBE_TEST("bezier-patch", BezierPatchShowsBothEvaluationsAgreeing) {
    Image image = Render("bezier-patch", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    BezierPatch b = DefaultPatch();
    int shown = 0, samples = 0;  // the corners are control points, drawn over both marks
    for (int i = 0; i <= 4; i++)
        for (int j = 0; j <= 4; j++) {
            if ((i == 0 || i == 4) && (j == 0 || j == 4)) continue;
            float s = i / 4.f, t = j / 4.f;
            vec2 dot = Screen(b.Point(s, t)), ring = Screen(b.PointFromCoefficients(s, t));
            Rgb centre = Pixel(image, int(dot.x + .5f), int(dot.y + .5f));
            int yellow = 0;  // the ring, 11 pixels across, round the coefficient point
            for (int a = 0; a < 8; a++) {
                vec2 p = ring + 4.5f * vec2(std::cos(a * float(M_PI) / 4), std::sin(a * float(M_PI) / 4));
                Rgb c = Pixel(image, int(p.x + .5f), int(p.y + .5f));
                yellow += c.r > 180 && c.g > 150 && c.b < 90;
            }
            samples++;
            shown += centre.r + centre.g + centre.b < 150 && yellow >= 5;
        }
    // a few are crossed by the control mesh's lines or control points
    EXPECT_GE(shown, samples - 4) << "the dots of one evaluation are not in the rings of the other";
}

}  // namespace
}  // namespace abinitio::test
