// Probes of tess-shapes (exercise of sec 19.2): the status counts 2 L^2 triangles as the level keys
// change L; the cylinder's and torus's silhouettes are where densely sampled CPU copies of the
// shader's functions project, and the torus has a hole. The demo's view is kit/TessScenes.h's; the
// silhouette test fails if it drifts.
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

constexpr int kShapeSize = 256;
const Camera kShapeCamera = kit::tess_scenes::ShapesCamera(kShapeSize, kShapeSize);

// The shader's cylinder or torus at (u, v), repeated on the CPU.
vec3 ShapePoint(bool torus, float u, float v) {
    float a = 2 * Pi * u, ca = std::cos(a), sa = -std::sin(a);
    if (!torus) return vec3(ca, -1 + 2 * v, sa);
    float b = 2 * Pi * v;
    vec3 n(std::cos(b) * ca, std::sin(b), std::cos(b) * sa);
    return vec3(ca, 0, sa) + .4f * n;
}

// The pixels a dense sampling of the shape projects to.
std::vector<bool> PredictedShape(bool torus) {
    std::vector<bool> mask(size_t(kShapeSize) * kShapeSize);
    const int nu = 1500, nv = 600;
    for (int i = 0; i <= nu; i++)
        for (int j = 0; j <= nv; j++) {
            vec2 q = ScreenPoint(ShapePoint(torus, float(i) / nu, float(j) / nv), kShapeCamera.fullview,
                                 kShapeSize, kShapeSize);
            int x = int(std::floor(q.x)), y = int(std::floor(q.y));
            if (x >= 0 && y >= 0 && x < kShapeSize && y < kShapeSize) mask[size_t(y) * kShapeSize + x] = true;
        }
    return mask;
}

PROBE_TEST("tess-shapes", ShapeTriangleCountFollowsTheLevelKeys) {
    EXPECT_EQ(RunWithKeys("tess-shapes", "", 64).status, QuadStatus(32));
    EXPECT_EQ(RunWithKeys("tess-shapes", "torus", 64, {kHalve}).status, QuadStatus(16));
    EXPECT_EQ(RunWithKeys("tess-shapes", "", 64, {kMinus, kMinus}).status, QuadStatus(30));
}

PROBE_TEST("tess-shapes", CylinderAndTorusSilhouettesAreWhereTheyProject) {
    for (bool torus : {false, true}) {
        Image image = Render("tess-shapes", torus ? "torus" : "", kShapeSize, kShapeSize, 0);
        ASSERT_FALSE(image.Empty());
        std::vector<bool> covered = Coverage(image), predicted = PredictedShape(torus),
                          other = PredictedShape(!torus);
        ASSERT_GT(Count(predicted), 8000);
        EXPECT_LT(Outside(covered, predicted, kShapeSize, 1), 8)
            << (torus ? "torus" : "cylinder") << ": stray";
        EXPECT_LT(Outside(predicted, covered, kShapeSize, 1), 8)
            << (torus ? "torus" : "cylinder") << ": missing";
        // and the other shape's silhouette does not fit
        EXPECT_GT(Outside(covered, other, kShapeSize, 1) + Outside(other, covered, kShapeSize, 1), 1000);
    }
}

// The torus's hole: along the screen's vertical centre line, background between the near tube and the
// far one (the hole seen through at 25 degrees), where the cylinder is solid.
PROBE_TEST("tess-shapes", TorusHasAHole) {
    Image torus = Render("tess-shapes", "torus", kShapeSize, kShapeSize, 0);
    Image cylinder = Render("tess-shapes", "", kShapeSize, kShapeSize, 0);
    ASSERT_FALSE(torus.Empty());
    ASSERT_FALSE(cylinder.Empty());
    vec2 centre = ScreenPoint(vec3(0, 0, 0), kShapeCamera.fullview, kShapeSize, kShapeSize);
    Rgb bg = Pixel(torus, 0, 0);
    EXPECT_LT(Distance(Pixel(torus, int(centre.x), int(centre.y)), bg), 12)
        << "the hole shows the background";
    EXPECT_GT(Distance(Pixel(cylinder, int(centre.x), int(centre.y)), bg), 12)
        << "the cylinder is in the way";
}

}  // namespace
}  // namespace abinitio::test
