// Probes of textured-face (exercise 12.5): the demo's textureTransform puts the portrait's eyes on
// the mesh's eye vertices (the photo's dark pupils are drawn there, unlit), and it is the transform
// that does it (one step of shift-Y moves them off, onto the cheeks).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Embedded.h"
#include "abinitio/MeshBasics.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
constexpr int kEyeVertex = 51;  // face.txt's eye_c; ReflectHalf keeps it and appends its mirror image

// Where the demo's first view (5 units away, turned 20 degrees about y) puts the two eye centres.
std::vector<vec2> EyePixels() {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    std::string error;
    const char *text = EmbeddedText("face.txt");
    EXPECT_TRUE(text && ReadFaceData(text, points, triangles, creases, &error)) << error;
    if (points.size() <= size_t(kEyeVertex)) return {};
    ReflectHalf(points, triangles, 0, 1e-3f);
    SetUnitSize(points);
    vec3 eye = points[kEyeVertex], mirrored(-eye.x, eye.y, eye.z);
    mat4 view = Camera(kSize, kSize, vec3(0, 20, 0), vec3(0, 0, -5), 30).fullview;
    EXPECT_TRUE(std::any_of(points.begin(), points.end(), [&](vec3 p) {
        return length(p - mirrored) < 1e-4f;
    })) << "the mirrored eye vertex is missing";
    return {ScreenPoint(eye, view, kSize, kSize), ScreenPoint(mirrored, view, kSize, kSize)};
}

// The darkest luminance within 2 pixels of p.
float Darkest(const Image &image, vec2 p) {
    float darkest = 255;
    for (int dy = -2; dy <= 2; dy++)
        for (int dx = -2; dx <= 2; dx++) {
            Rgb c = Pixel(image, int(p.x) + dx, int(p.y) + dy);
            darkest = std::min(darkest, .299f * c.r + .587f * c.g + .114f * c.b);
        }
    return darkest;
}

PROBE_TEST("textured-face", PortraitsEyesLandOnTheMeshsEyes) {
    std::vector<vec2> eyes = EyePixels();
    ASSERT_EQ(eyes.size(), 2u);
    Image aligned = Render("textured-face", "", kSize, kSize, .3, "0.1 key U");                 // unlit
    Image moved = Render("textured-face", "", kSize, kSize, .3, "0.1 key U; 0.2 key Y shift");  // dy - .05
    Image restored = Render("textured-face", "", kSize, kSize, .4, "0.1 key U; 0.2 key Y shift; 0.3 key R");
    ASSERT_FALSE(aligned.Empty() || moved.Empty() || restored.Empty());
    for (vec2 e : eyes) {
        float a = Darkest(aligned, e), m = Darkest(moved, e), r = Darkest(restored, e);
        std::printf("eye vertex at (%.0f, %.0f): darkest %.0f aligned, %.0f moved, %.0f reset\n", e.x, e.y, a,
                    m, r);
        EXPECT_LT(a, 70) << "the photo's pupil is not on the mesh's eye";
        EXPECT_GT(m, a + 50) << "moving the texture should move the pupil off the eye";
        EXPECT_LT(r, 70) << "R should restore the aligning transform";
    }
}

}  // namespace
}  // namespace abinitio::test
