// Probes of bump-mesh (exercise 15.6): the bump-mapped cow differs from the plain one exactly where
// the bump map (shown by the normals variant) tilts off flat, and nowhere else; dragging the light's
// disk from the upper left to the upper right moves the highlight and the lit side with it.
#include <algorithm>
#include <cstdio>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/BumpMeshScene.h"
#include "kit/MeshScene.h"
#include "probes/Geometry.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 320;
const Rgb kBackground = probes::ToRgb(kit::mesh_scene::kBackground);  // (46, 51, 61)

// Where the demo puts its light at first (kit/BumpMeshScene.h: eye space (-.6, .6, -3)).
vec2 LightPixel() {
    Camera camera = kit::mesh_scene::StartCamera(kSize, kSize);
    return ScreenPoint(kit::bump_mesh_scene::kLightEye, camera.persp, kSize, kSize);
}
bool IsDisk(Rgb p) { return p.r > 150 && p.g < 90 && p.b < 90; }
bool IsMesh(Rgb p) { return Distance(p, kBackground) > 12 && !IsDisk(p); }
int Brightness(Rgb p) { return p.r + p.g + p.b; }

PROBE_TEST("bump-mesh", BumpsShowExactlyWhereTheDepthMapHasRelief) {
    Image bumped = Render("bump-mesh", "", kSize, kSize, 1),
          plain = Render("bump-mesh", "plain", kSize, kSize, 1),
          normals = Render("bump-mesh", "normals", kSize, kSize, 1);
    ASSERT_FALSE(bumped.Empty() || plain.Empty() || normals.Empty());
    int relief = 0, reliefDiffers = 0, flat = 0, flatDiffers = 0;
    for (int y = 1; y < kSize - 1; y++)
        for (int x = 1; x < kSize - 1; x++) {
            // whole 3x3 neighbourhoods of the mesh, away from the silhouette and the light's disk
            bool inside = true;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) inside = inside && IsMesh(Pixel(normals, x + dx, y + dy));
            if (!inside) continue;
            int d = Distance(Pixel(bumped, x, y), Pixel(plain, x, y));
            int tilt = Distance(Pixel(normals, x, y), Rgb{127, 127, 255});  // GetNormals' flat (0, 0, 1)
            if (tilt > 40) relief++, reliefDiffers += d > 12;
            if (tilt <= 2) flat++, flatDiffers += d > 6;
        }
    std::printf("bump-mesh: %d relief pixels, %d differ; %d flat pixels, %d differ\n", relief, reliefDiffers,
                flat, flatDiffers);
    EXPECT_GT(relief, 1500) << "the cow's patches should show in the bump map";
    EXPECT_GT(flat, 10000);
    EXPECT_GT(reliefDiffers, relief * 7 / 10) << "the bump map does not change the shading on the relief";
    EXPECT_LT(flatDiffers, flat / 100) << "the shading changed where the depth map is flat";
}

// Mean brightness of the mesh pixels left and right of the image's middle, and the centroid of the
// brightest ones (within 60 of the brightest: the highlights).
struct Lighting {
    double left = 0, right = 0;
    vec2 highlight;
};
Lighting Measure(const Image &image) {
    int brightest = 0, nLeft = 0, nRight = 0, nHigh = 0;
    Lighting m;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            if (!IsMesh(p)) continue;
            brightest = std::max(brightest, Brightness(p));
            (x < kSize / 2 ? m.left : m.right) += Brightness(p);
            (x < kSize / 2 ? nLeft : nRight)++;
        }
    vec2 sum(0, 0);
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++)
            if (IsMesh(Pixel(image, x, y)) && Brightness(Pixel(image, x, y)) > brightest - 60)
                sum = sum + vec2(float(x), float(y)), nHigh++;
    m.left /= std::max(nLeft, 1), m.right /= std::max(nRight, 1);
    m.highlight = sum * (1.f / std::max(nHigh, 1));
    return m;
}

PROBE_TEST("bump-mesh", DraggingTheLightMovesTheHighlight) {
    vec2 from = LightPixel(), to = from + vec2(240, 0);  // from the upper left to the upper right
    Image before = Render("bump-mesh", "", kSize, kSize, 1),
          after = Render("bump-mesh", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(before.Empty() || after.Empty());
    EXPECT_TRUE(IsDisk(Pixel(before, int(from.x), int(from.y)))) << "the light's disk is not where expected";
    EXPECT_TRUE(IsDisk(Pixel(after, int(to.x), int(to.y)))) << "the disk did not follow the drag";
    Lighting a = Measure(before), b = Measure(after);
    std::printf("left / right halves %.0f / %.0f before, %.0f / %.0f after; highlight x %.0f -> %.0f\n",
                a.left, a.right, b.left, b.right, a.highlight.x, b.highlight.x);
    EXPECT_GT(a.left, a.right) << "lit from the upper left, the left half should be the brighter";
    EXPECT_GT(b.right, b.left) << "lit from the upper right, the right half should be the brighter";
    EXPECT_GT(b.highlight.x, a.highlight.x + 25) << "the highlight should move right with the light";
}

}  // namespace
}  // namespace abinitio::test
