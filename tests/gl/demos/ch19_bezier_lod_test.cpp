// Probes of bezier-lod (secs 19.5, 19.6): fewer triangles (GL_PRIMITIVES_GENERATED, read from the
// demo's status) when the teapot is farther, while the fixed level does not change; no cracks between
// patches; the sub-quads exceed the maximum level yet cover the whole patch; the magnifier shows the
// edges enlarged.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "probes/Patch.h"

namespace abinitio::test {
namespace {

using namespace patches;

PROBE_TEST("bezier-lod", FartherTeapotGeneratesFewerTriangles) {
    long nearCount = TrianglesReported("bezier-lod", ""), farCount = TrianglesReported("bezier-lod", "far"),
         dollied = TrianglesReported("bezier-lod", "", -60);  // wheel: 6 units farther
    printf("bezier-lod triangles: near %ld, far variant %ld, dollied %ld\n", nearCount, farCount, dollied);
    EXPECT_GT(nearCount, 4000);
    EXPECT_LT(farCount, nearCount / 2) << "level of detail: a smaller teapot on screen needs fewer triangles";
    EXPECT_LT(dollied, nearCount * 2 / 3);
    EXPECT_GE(farCount, 32 * 2 * 2 * 2) << "at least the minimum level 2";
    // without the control shader the count is the same at any distance
    long fixedNear = TrianglesReported("bezier-lod", "fixed"),
         fixedFar = TrianglesReported("bezier-lod", "fixed", -60);
    EXPECT_EQ(fixedNear, 32 * 16 * 16 * 2);
    EXPECT_EQ(fixedFar, fixedNear);
}

PROBE_TEST("bezier-lod", LodTeapotHasNoCracks) {
    bool ok = false;
    std::vector<bool> mask = TeapotMask(kTeapotCamera, &ok);
    if (!ok) GTEST_SKIP() << "teapot asset missing";
    Image image = Render("bezier-lod", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    TeapotCover c = CoverTeapot(image, mask);
    EXPECT_GT(c.covered, c.inside * 995 / 1000)
        << "background through the teapot: patches disagree on an edge";
    EXPECT_LT(c.outside, 30);
}

PROBE_TEST("bezier-lod", SubQuadsExceedTheMaximumLevelAndCoverThePatch) {
    long n = TrianglesReported("bezier-lod", "subquads");
    EXPECT_EQ(n, 3 * 3 * 32 * 32 * 2) << "3 x 3 sub-quads at level 32";
    EXPECT_GT(n, 64 * 64 * 2) << "more than one patch at GL_MAX_TESS_GEN_LEVEL 64 gives";
    Image image = Render("bezier-lod", "subquads", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<bool> mask = Coverage(DefaultPatch(), kPatchCamera);
    int inside = 0, blue = Count(image, Grow(mask, -2), true, IsBlue, &inside);
    EXPECT_GT(blue, inside * 99 / 100) << "the sub-quads leave gaps";
    EXPECT_LT(Count(image, Grow(mask, 2), false, IsBlue), 20);
    // the checkerboard: both tints appear, each over a good share of the patch
    auto light = [](Rgb p) { return IsBlue(p) && p.g > 150; };
    int lightCount = Count(image, mask, true, light);
    EXPECT_GT(lightCount, inside / 5);
    EXPECT_LT(lightCount, inside * 4 / 5);
}

PROBE_TEST("bezier-lod", MagnifierShowsTheTriangleEdgesEnlarged) {
    Image image = Render("bezier-lod", "magnifier", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // the display (top left, 140 x 140 from (10, kSize - 150)) shows teapot and dark edge blocks
    int teapot = 0, edge = 0, n = 0;
    for (int y = kSize - 145; y < kSize - 15; y++)
        for (int x = 15; x < 145; x++, n++) {
            Rgb p = Pixel(image, x, y);
            teapot += p.r > p.b && !IsBackground(p);
            edge += p.r + p.g + p.b < 250 && p.r > p.b;
        }
    EXPECT_GT(teapot, n * 9 / 10);
    EXPECT_GT(edge, n / 10) << "edge lines, enlarged";
}

}  // namespace
}  // namespace abinitio::test
