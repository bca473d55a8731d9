// Probes of textured-face (sec 12.5, figure 12-10): with lighting off, the texel under each visible
// vertex is the one textureTransform (moved by X, Y and scaled by S) predicts; one-sided: the back is
// plain, the front textured.
//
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
#include "kit/SmoothFaceScene.h"
#include "probes/Texels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;

// The face as TexturedFace builds it: reflected, unit size, uv = .5 (1 + x, 1 + y); and where its
// initial view (5 units away, turned 20 degrees about y) puts each point.
struct Face {
    std::vector<vec3> points;
    std::vector<vec2> uvs, screen;
    Face() {
        std::vector<int3> triangles;
        std::vector<int2> creases;
        std::string error;
        const char *text = EmbeddedText("face.txt");
        EXPECT_TRUE(text && ReadFaceData(text, points, triangles, creases, &error)) << error;
        ReflectHalf(points, triangles, 0, 1e-3f);
        SetUnitSize(points);
        mat4 view = kit::smooth_face_scene::StartCamera(kSize, kSize).fullview;
        for (vec3 p : points) {
            uvs.push_back(vec2(1 + p.x, 1 + p.y) * .5f);
            screen.push_back(ScreenPoint(p, view, kSize, kSize));
        }
    }
};

const Face &TheFace() {
    static Face face;
    return face;
}

// At each face vertex inside the silhouette, the unlit UV test image's texel at s uv + (dx, dy) against
// the pixel there. (Vertices hidden behind the nose show other texels, so a few fail even when the
// mapping is right.)
Matches CompareFace(const Image &image, float dx, float dy, float s) {
    const Face &face = TheFace();
    const Image &uvTest = Asset("uvtest.png");
    Rgb background = Pixel(image, 2, 2);
    Matches m;
    for (size_t i = 0; i < face.points.size(); i++) {
        vec2 uv = face.uvs[i] * s + vec2(dx, dy);
        Rgb texel;
        if (!Inside(image, face.screen[i], 3) || !UniformTexel(uvTest, uv, 8, texel)) continue;
        int x = int(face.screen[i].x), y = int(face.screen[i].y);
        bool edge = false;  // on the silhouette the pixel may be background
        for (int dy = -2; dy <= 2; dy++)
            for (int dx = -2; dx <= 2; dx++) edge |= Distance(Pixel(image, x + dx, y + dy), background) < 30;
        if (edge) continue;
        m.checked++;
        m.matched += Distance(Pixel(image, int(face.screen[i].x), int(face.screen[i].y)), texel) <= 24;
    }
    return m;
}

PROBE_TEST("textured-face", FaceTextureTransformKeysMoveAndScaleTexture) {
    // The keys' steps as the demo takes them: X and Y move by .05, S scales by 1.1.
    float dx = 0, dy = 0, s = 1;
    for (int i = 0; i < 5; i++) dx += .05f;
    for (int i = 0; i < 3; i++) dy -= .05f;
    s = s * 1.1f * 1.1f * 1.1f;
    struct Case {
        std::string keys;
        float dx, dy, s;
    } cases[] = {
        {"", 0, 0, 1},
        {"0.3 key X; 0.3 key X; 0.3 key X; 0.3 key X; 0.3 key X", dx, 0, 1},
        {"0.3 key Y shift; 0.3 key Y shift; 0.3 key Y shift", 0, dy, 1},
        {"0.3 key S; 0.3 key S; 0.3 key S; 0.3 key X; 0.3 key X; 0.3 key X; 0.3 key X; 0.3 key X", dx, 0, s}};
    for (const Case &c : cases) {
        std::string events = "0.1 key T; 0.2 key U" + (c.keys.empty() ? "" : "; " + c.keys);
        Image image = Render("textured-face", "", kSize, kSize, .5, events);
        ASSERT_FALSE(image.Empty());
        Matches right = CompareFace(image, c.dx, c.dy, c.s);
        std::printf("keys '%s': %d of %d vertices show the predicted texel\n", c.keys.c_str(), right.matched,
                    right.checked);
        EXPECT_GT(right.checked, 30) << c.keys;
        EXPECT_GT(right.Fraction(), .9) << c.keys << ": the texture is not where textureTransform puts it";
        if (!c.keys.empty()) {
            Matches untransformed = CompareFace(image, 0, 0, 1);
            std::printf("   untransformed prediction: %d of %d\n", untransformed.matched,
                        untransformed.checked);
            EXPECT_LT(untransformed.Fraction(), .7) << c.keys << ": the keys did not move the texture";
        }
    }
}

PROBE_TEST("textured-face", FaceOneSidedBackIsPlain) {
    Image front = Render("textured-face", "one-sided", kSize, kSize);
    Image back = Render("textured-face", "one-sided", kSize, kSize, .2, "0.1 key B");
    Image twoSidedBack = Render("textured-face", "", kSize, kSize, .2, "0.1 key B");
    ASSERT_FALSE(front.Empty() || back.Empty() || twoSidedBack.Empty());
    int nFront = 0, nBack = 0;
    double bf = Busyness(front, &nFront), bb = Busyness(back, &nBack), bt = Busyness(twoSidedBack);
    std::printf("step between neighbours: one-sided front %.2f, back %.2f; two-sided back %.2f\n", bf, bb,
                bt);
    EXPECT_GT(nFront, 20000) << "the face is too small";
    EXPECT_GT(nBack, 20000) << "the back of the face is missing";
    EXPECT_GT(bf, 3 * bb) << "the front is not textured, or the back is";
    EXPECT_GT(bt, 3 * bb) << "the two-sided face's back should be textured";
    // Plain means the default skin colour: red over green over blue on most of the back.
    int skin = 0, covered = 0;
    Rgb background = Pixel(back, 2, 2);
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(back, x, y);
            if (Distance(p, background) < 20) continue;
            covered++;
            float sum = float(p.r + p.g + p.b);
            skin += sum > 0 && std::fabs(p.r / sum - .428f) < .04f && std::fabs(p.g / sum - .316f) < .04f;
        }
    EXPECT_GT(skin, covered * 8 / 10) << "the back is not the plain skin colour";
}

}  // namespace
}  // namespace abinitio::test

// Probes of textured-face (exercise 12.5): the demo's textureTransform puts the portrait's eyes on
// the mesh's eye vertices (the photo's dark pupils are drawn there, unlit), and it is the transform
// that does it (one step of shift-Y moves them off, onto the cheeks).
namespace abinitio::test::transform {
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
    mat4 view = kit::smooth_face_scene::StartCamera(kSize, kSize).fullview;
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
}  // namespace abinitio::test::transform
