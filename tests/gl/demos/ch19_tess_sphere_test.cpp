// Probes of tess-sphere (sec 19.2): the status counts 2 L^2 triangles as the level keys change L; the
// globe's silhouette is a circle of the radius the camera predicts and it is textured (ocean and land);
// displacement raises the ground above the sphere. The demo's view is kit/TessScenes.h's; the silhouette
// test fails if it drifts.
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

constexpr int kSphereSize = 256;
const Camera kSphereCamera = kit::tess_scenes::SphereCamera(kSphereSize, kSphereSize);

PROBE_TEST("tess-sphere", SphereTriangleCountFollowsTheLevelKeys) {
    EXPECT_EQ(RunWithKeys("tess-sphere", "", 64).status, QuadStatus(48));
    EXPECT_EQ(RunWithKeys("tess-sphere", "wireframe", 64).status, QuadStatus(24))
        << "wireframe starts coarser";
    std::vector<std::string> down16(16, kMinus);
    EXPECT_EQ(RunWithKeys("tess-sphere", "texture", 64, down16).status, QuadStatus(32));
    down16.push_back(kHalve);
    EXPECT_EQ(RunWithKeys("tess-sphere", "", 64, down16).status, QuadStatus(16));
}

// The silhouette's distance from the projected centre along 720 rays: where each ray leaves the last
// covered pixel (found from outside in, so dark pixels inside the disc cannot pass for background).
std::vector<float> SilhouetteRadii(const std::vector<bool> &covered, int size) {
    vec2 centre = ScreenPoint(vec3(0, 0, 0), kSphereCamera.fullview, size, size);
    std::vector<float> radii;
    for (int k = 0; k < 720; k++) {
        float a = 2 * Pi * k / 720;
        for (float r = size / 2.f - 1; r > 0; r -= .25f) {
            int x = int(std::floor(centre.x + r * std::cos(a))),
                y = int(std::floor(centre.y + r * std::sin(a)));
            if (covered[size_t(y) * size + x]) {
                radii.push_back(r);
                break;
            }
        }
    }
    return radii;
}

// A unit sphere 5 away under a 30-degree view: radius (H/2) tan(asin(1/5)) / tan(15 degrees).
float PredictedSphereRadius() {
    return kSphereSize / 2.f * std::tan(std::asin(1 / 5.f)) / std::tan(15 * Pi / 180);
}

PROBE_TEST("tess-sphere", UndisplacedGlobeIsRoundAndTextured) {
    Image image = Render("tess-sphere", "texture", kSphereSize, kSphereSize, 0);
    ASSERT_FALSE(image.Empty());
    std::vector<float> radii = SilhouetteRadii(Coverage(image), kSphereSize);
    float r = PredictedSphereRadius();
    ASSERT_EQ(radii.size(), 720u);
    for (float d : radii) ASSERT_NEAR(d, r, 1.5f) << "silhouette pixel off the predicted circle";
    // Textured: blue ocean and green or brown land both cover a good share of the disc.
    int ocean = 0, land = 0, disc = 0;
    for (int y = 0; y < kSphereSize; y++)
        for (int x = 0; x < kSphereSize; x++) {
            vec2 q(x + .5f, y + .5f);
            if (length(q - vec2(kSphereSize / 2.f, kSphereSize / 2.f)) > r - 3) continue;
            disc++;
            Rgb p = Pixel(image, x, y);
            ocean += p.b > p.r + 30 && p.b > p.g + 20;
            land += (p.g > p.b + 15 || p.r > p.b + 15);
        }
    EXPECT_GT(ocean, disc / 5) << "too little ocean";
    EXPECT_GT(land, disc / 10) << "too little land";
}

// Displacement only raises the ground: the default's silhouette contains the undisplaced circle and
// reaches beyond it where mountains meet the limb, but no farther than the displacement allows.
PROBE_TEST("tess-sphere", DisplacedGlobeRisesAboveTheSphere) {
    Image plain = Render("tess-sphere", "texture", kSphereSize, kSphereSize, 0);
    Image earth = Render("tess-sphere", "", kSphereSize, kSphereSize, 0);
    ASSERT_FALSE(plain.Empty());
    ASSERT_FALSE(earth.Empty());
    std::vector<bool> plainCover = Coverage(plain), earthCover = Coverage(earth);
    EXPECT_LT(Outside(plainCover, earthCover, kSphereSize, 1), 3) << "displacement pulled the ground in";
    int beyond = Outside(earthCover, plainCover, kSphereSize, 1);
    EXPECT_GT(beyond, 20) << "no mountains above the limb";
    std::vector<float> radii = SilhouetteRadii(earthCover, kSphereSize);
    float r = PredictedSphereRadius();
    for (float d : radii) ASSERT_LT(d, 1.08f * r + 2) << "higher than an 8% displacement";
    EXPECT_GT(MeanDifference(plain, earth), 2) << "bump and displacement change the shading";
}

}  // namespace
}  // namespace abinitio::test
