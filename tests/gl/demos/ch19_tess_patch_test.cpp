// Probes of tess-patch (sec 19.3, exercise 1): the GPU patch is shaded exactly where the CPU
// BezierPatch projects, with the 2 x 16 x 16 triangles its status counts, and follows a dragged
// control point; the lines variant draws the triangles over the shading.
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

PROBE_TEST("tess-patch", GpuPatchIsShadedWhereTheCpuPatchProjects) {
    ExpectShadedWhereTheDefaultPatchProjects(Render("tess-patch", "", kSize, kSize, 1));
    EXPECT_EQ(TrianglesReported("tess-patch", ""), 16 * 16 * 2) << "level 16: 16 x 16 quads";
}

PROBE_TEST("tess-patch", DraggingAControlPointMovesTheGpuSurface) {
    ExpectDragMovesTheDefaultPatch("tess-patch");
}

PROBE_TEST("tess-patch", LinesVariantDrawsTheTrianglesOverTheShading) {
    Image plain = Render("tess-patch", "", kSize, kSize, 1),
          lines = Render("tess-patch", "lines", kSize, kSize, 1);
    ASSERT_FALSE(plain.Empty() || lines.Empty());
    std::vector<bool> inner = Grow(Coverage(DefaultPatch(), kPatchCamera), -3);
    auto dark = [](Rgb p) { return p.r + p.g + p.b < 200 && p.b > p.r; };
    int inside = 0, wire = Count(lines, inner, true, dark, &inside);
    EXPECT_GT(wire, inside / 10) << "dark-blue triangle edges cover the patch";
    EXPECT_LT(wire, inside * 7 / 10) << "the shading shows between them";
    EXPECT_LT(Count(plain, inner, true, dark), wire / 5);
}

}  // namespace
}  // namespace abinitio::test
