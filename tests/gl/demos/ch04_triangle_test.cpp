// Probes of triangle (sec 4.3, figure 4-3): the colourful triangle's corners are red, green and
// blue with a mix inside and white outside.
#include "Harness.h"
#include "probes/Geometry.h"

namespace abinitio::test {
namespace {

using namespace probes;

// Triangle corners (clip space) and colours as the book gives them (sec 4.3).
const vec2 corners[] = {{-.45f, -.45f}, {.1f, .45f}, {.75f, 0}};
const vec3 cornerColors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

PROBE_TEST("triangle", TriangleCornersAreRGBWithMixInside) {
    Image image = Render("triangle", "", 256, 256);
    ASSERT_FALSE(image.Empty());
    vec2 centroid = (corners[0] + corners[1] + corners[2]) / 3;
    for (int i = 0; i < 3; i++) {
        // A tenth of the way from a corner to the centroid: 90% that corner's colour, 10% the
        // centroid's even mix, as interpolation predicts.
        vec2 p = lerp(corners[i], centroid, .1f);
        vec3 expect = .9f * cornerColors[i] + .1f * vec3(1.f / 3);
        Rgb e = ToRgb(expect), got = PixelAt(image, ToPixels(p, 256, 256));
        EXPECT_TRUE(Near(got, e.r, e.g, e.b, 12))
            << "corner " << i << ": " << got.r << "," << got.g << "," << got.b;
        // Beyond the corner, away from the centroid: white background.
        vec2 out = ToPixels(corners[i], 256, 256) + 8 * normalize(corners[i] - centroid);
        EXPECT_TRUE(Near(PixelAt(image, out), 255, 255, 255, 0)) << "outside corner " << i;
    }
    Rgb mid = PixelAt(image, ToPixels(centroid, 256, 256));
    EXPECT_TRUE(Near(mid, 85, 85, 85, 12)) << "centroid " << mid.r << "," << mid.g << "," << mid.b;
    // Beyond each edge (the edge's midpoint pushed away from the centroid) is white too.
    for (int i = 0; i < 3; i++) {
        vec2 m = (corners[i] + corners[(i + 1) % 3]) / 2;
        vec2 out = ToPixels(m, 256, 256) + 6 * normalize(m - centroid);
        EXPECT_TRUE(Near(PixelAt(image, out), 255, 255, 255, 0)) << "outside edge " << i;
    }
    for (vec2 p : {vec2(3, 3), vec2(250, 250), vec2(3, 250), vec2(250, 3)})
        EXPECT_TRUE(Near(PixelAt(image, p), 255, 255, 255, 0));
}

}  // namespace
}  // namespace abinitio::test
