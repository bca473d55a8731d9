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

}  // namespace
}  // namespace abinitio::test
