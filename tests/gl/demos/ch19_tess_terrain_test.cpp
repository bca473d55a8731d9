// Probes of tess-terrain (sec 19.1 and its exercise): the triangles GL_PRIMITIVES_GENERATED counts
// (shown in the demo's status) are 2 L^2 for level L as the keys change it; the terrain is displaced
// (its flat variant covers exactly the projected quad, the default does not) and both are bump-mapped.
// The demo's view is kit/TessScenes.h's; the coverage test fails if it drifts.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/TessScenes.h"
#include "probes/Tess.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kTerrainSize = 256;
const Camera kTerrainCamera = kit::tess_scenes::TerrainCamera(kTerrainSize, kTerrainSize);

PROBE_TEST("tess-terrain", TerrainTriangleCountFollowsTheLevelKeys) {
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64).status, QuadStatus(32));
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64, {kHalve}).status, QuadStatus(16));
    EXPECT_EQ(RunWithKeys("tess-terrain", "wireframe", 64).status, QuadStatus(16))
        << "wireframe starts coarser";
    EXPECT_EQ(RunWithKeys("tess-terrain", "flat", 64, {kHalve, kPlus}).status, QuadStatus(17));
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64, {kDouble, kPlus}).status, QuadStatus(64))
        << "64 is the most";
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64, {kHalve, kHalve, kHalve, kHalve, kHalve, kMinus}).status,
              QuadStatus(1))
        << "1 is the least";
}

// The flat variant covers the projected quad [-1,1]^2 exactly; the displaced terrain rises above it.
PROBE_TEST("tess-terrain", FlatVariantIsTheQuadAndTheDefaultIsDisplaced) {
    Image flat = Render("tess-terrain", "flat", kTerrainSize, kTerrainSize, 0);
    Image terrain = Render("tess-terrain", "", kTerrainSize, kTerrainSize, 0);
    ASSERT_FALSE(flat.Empty());
    ASSERT_FALSE(terrain.Empty());
    // The quad's projection: inside all four edges of the (convex) projected corners.
    vec2 c[4];
    const vec3 corners[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    for (int i = 0; i < 4; i++)
        c[i] = ScreenPoint(corners[i], kTerrainCamera.fullview, kTerrainSize, kTerrainSize);
    std::vector<bool> quad(size_t(kTerrainSize) * kTerrainSize);
    for (int y = 0; y < kTerrainSize; y++)
        for (int x = 0; x < kTerrainSize; x++) {
            vec2 p(x + .5f, y + .5f);
            bool in = true;
            for (int i = 0; i < 4; i++) {
                vec2 e = c[(i + 1) % 4] - c[i], d = p - c[i];
                in = in && e.x * d.y - e.y * d.x > 0;
            }
            quad[size_t(y) * kTerrainSize + x] = in;
        }
    std::vector<bool> flatCover = Coverage(flat), terrainCover = Coverage(terrain);
    ASSERT_GT(Count(quad), 10000) << "the quad should fill much of the view";
    EXPECT_LT(Outside(flatCover, quad, kTerrainSize, 1), 5) << "flat variant outside the projected quad";
    EXPECT_LT(Outside(quad, flatCover, kTerrainSize, 1), 5)
        << "projected quad not covered by the flat variant";
    // Displacement along +z lifts the terrain up the screen: it covers pixels above the quad's far edge.
    int above = Outside(terrainCover, quad, kTerrainSize, 2);
    EXPECT_GT(above, 300) << "the default terrain should rise above the flat quad";
    EXPECT_GT(MeanDifference(flat, terrain), 10);
}

// Fig. 19-2's "flat, bump-mapped": with no displacement (heightScale 0) the bump map still shades the
// quad, so turning it off (B) changes the picture about as much as it does on the displaced terrain;
// and the bumps tilted away from the eye stay lit (two-sided lighting must not flip them to black).
PROBE_TEST("tess-terrain", FlatVariantIsStillBumpMapped) {
    Image flatBump = RunWithKeys("tess-terrain", "flat", kTerrainSize).image;
    Image flatPlain = RunWithKeys("tess-terrain", "flat", kTerrainSize, {"B"}).image;
    Image terrainBump = RunWithKeys("tess-terrain", "", kTerrainSize).image;
    Image terrainPlain = RunWithKeys("tess-terrain", "", kTerrainSize, {"B"}).image;
    ASSERT_FALSE(flatBump.Empty());
    ASSERT_FALSE(flatPlain.Empty());
    double flatChange = MeanDifference(flatBump, flatPlain),
           terrainChange = MeanDifference(terrainBump, terrainPlain);
    // Over the whole picture, about half of it sky; both change by about 3 a channel (0 on the
    // flat quad when heightScale also scaled the bump normal).
    EXPECT_GT(flatChange, 1.5) << "a height scale of 0 cancelled the bump normal";
    EXPECT_GT(flatChange, terrainChange / 2)
        << "the flat quad's bumps are much fainter than the terrain's (" << terrainChange << ")";
    // A bump normal tilted away from the eye is still on the upper side: lit, not flipped to black.
    for (const Image *image : {&flatBump, &terrainBump}) {
        int black = 0;
        for (int y = 0; y < image->height; y++)
            for (int x = 0; x < image->width; x++) {
                Rgb c = Pixel(*image, x, y);
                black += std::max({c.r, c.g, c.b}) < 30;
            }
        EXPECT_LT(black, 10) << (image == &flatBump ? "flat" : "terrain") << ": near-black pixels " << black;
    }
}

}  // namespace
}  // namespace abinitio::test
