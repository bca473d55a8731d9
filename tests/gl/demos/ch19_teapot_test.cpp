// Probes of teapot (sec 19.3, exercise 2): the GPU teapot covers the region its CPU-tessellated
// patches project to, with the triangles its level implies; the patches variant colours each patch.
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

PROBE_TEST("teapot", GpuTeapotCoversTheRegionItsCpuPatchesProject) {
    bool ok = false;
    std::vector<bool> mask = TeapotMask(kTeapotCamera, &ok);
    if (!ok) GTEST_SKIP() << "teapot asset missing";
    Image image = Render("teapot", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    TeapotCover c = CoverTeapot(image, mask);
    EXPECT_GT(c.inside, kSize * kSize / 10) << "a plausible size";
    EXPECT_LT(c.inside, kSize * kSize / 2);
    EXPECT_GT(c.covered, c.inside * 99 / 100) << "holes in the GPU teapot";
    EXPECT_LT(c.outside, 30) << "teapot pixels outside its projection";
    // no black shading inside the outline (a guard only: llvmpipe hides a NaN normal at a collapsed corner)
    auto black = [](Rgb p) { return p.r + p.g + p.b < 60; };
    EXPECT_LT(Count(image, mask, true, black), 20);
    EXPECT_EQ(TrianglesReported("teapot", ""), 32 * 16 * 16 * 2);
}

PROBE_TEST("teapot", PatchesVariantColoursEachPatch) {
    Image image = Render("teapot", "patches", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // distinct hues (binned coarsely) covering a fair number of pixels each
    std::vector<int> bins(64, 0);
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            if (IsBackground(p) || p.r + p.g + p.b < 90) continue;
            int m = std::max({p.r, p.g, p.b});
            bins[(p.r * 3 / (m + 1)) * 16 + (p.g * 3 / (m + 1)) * 4 + p.b * 3 / (m + 1)]++;
        }
    EXPECT_GE(std::count_if(bins.begin(), bins.end(), [](int n) { return n > 300; }), 5);
}

}  // namespace
}  // namespace abinitio::test
