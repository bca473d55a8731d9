// Probes of tess-mesh (sec 19.7): the silhouette is the plain mesh's with zero displacement and grows
// with it, and the back faces are lit in one pass (dark without the reversal). The demo's view is
// repeated here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"
#include "probes/Patch.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace patches;
using namespace probes;

const Camera kCowCamera(kSize, kSize, vec3(15, 145, 0), vec3(0, 0, -5), 30);

// The cow as the demo places it (fitted into +/-1), projected.
std::vector<bool> CowMask(bool *ok) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    *ok = ReadAsciiObj(std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/spot/spot_triangulated.obj", points,
                       triangles);
    SetUnitSize(points);
    return Rasterize(points, triangles, kCowCamera);
}

PROBE_TEST("tess-mesh", SilhouetteIsThePlainMeshsAndGrowsWithDisplacement) {
    bool ok = false;
    std::vector<bool> mask = CowMask(&ok);
    ASSERT_TRUE(ok);
    Image flat = Render("tess-mesh", "flat", kSize, kSize, 1),
          bumpy = Render("tess-mesh", "", kSize, kSize, 1);
    ASSERT_FALSE(flat.Empty() || bumpy.Empty());
    int inside = 0, covered = Count(flat, Grow(mask, -2), true, NotBackground, &inside);
    EXPECT_GT(inside, 15000);
    EXPECT_GT(covered, inside * 995 / 1000) << "zero displacement: the plain mesh's silhouette";
    EXPECT_LT(Count(flat, Grow(mask, 2), false, NotBackground), 30);
    int flatArea = CountPixels(flat, NotBackground), bumpyArea = CountPixels(bumpy, NotBackground);
    printf("tess-mesh silhouette: flat %d, displaced %d pixels\n", flatArea, bumpyArea);
    EXPECT_GT(bumpyArea, flatArea * 105 / 100) << "displacement along the normals grows the silhouette";
    EXPECT_GT(Count(bumpy, Grow(mask, -2), true, NotBackground), inside * 995 / 1000)
        << "and never shrinks it";
    EXPECT_GT(Count(bumpy, Grow(mask, 3), false, NotBackground), 500) << "beyond the plain silhouette";
}

PROBE_TEST("tess-mesh", BackFacesAreLitInOnePass) {
    Image lit = Render("tess-mesh", "open", kSize, kSize, 1),
          unlit = Render("tess-mesh", "unlit-backs", kSize, kSize, 1);
    ASSERT_FALSE(lit.Empty() || unlit.Empty());
    auto black = [](Rgb p) { return std::max({p.r, p.g, p.b}) < 45; };
    int litArea = CountPixels(lit, NotBackground), unlitArea = CountPixels(unlit, NotBackground);
    int litBlack = CountPixels(lit, black), unlitBlack = CountPixels(unlit, black);
    printf("tess-mesh back faces: reversed %d of %d black, unlit %d of %d black\n", litBlack, litArea,
           unlitBlack, unlitArea);
    EXPECT_GT(litArea, 15000);
    EXPECT_EQ(litArea, unlitArea) << "the same geometry either way";
    EXPECT_GT(unlitBlack, unlitArea / 10) << "the opening shows back faces (dark when not reversed)";
    // where the unreversed back faces are black, the reversed ones are lit (the few black pixels left
    // are front faces turned from the light, black in both)
    int stillBlack = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) stillBlack += black(Pixel(unlit, x, y)) && black(Pixel(lit, x, y));
    EXPECT_LT(stillBlack, unlitBlack / 20) << "reversed normals light the back faces";
    EXPECT_LT(litBlack, unlitBlack / 20);
}

}  // namespace
}  // namespace abinitio::test
