// Probes of chapter 9's picture. faceted-cube (figure 9-4): on the left the original colourful
// cube, unlit; on the right the faceted cube, its corner colours times the shade equation 9-1
// gives for each face's normal and the light. Flat-shaded, each right face is one colour; in one
// colour, each right face has one grey shade. Drag and wheel work through the camera.
#include <algorithm>
#include <cmath>
#include <map>

#include "abinitio/Camera.h"
#include "kit/Cube.h"
#include "kit/FacetedCubeScene.h"
#include "probes/Cube.h"

namespace abinitio::test {
using namespace abinitio::kit;
namespace {

using namespace probes;
using namespace abinitio::kit::cube;

constexpr int W = 512, H = 256;  // square viewports of 256 x 256

using namespace abinitio::kit::faceted_cube_scene;

// The demo's starting view, as its Camera makes it for one (square) viewport; the cube scaled by
// kCubeSize.
const Camera kStart(W / 2, H, kCameraRotation, kCameraTranslation, kFov);
mat4 StartModelview() { return kStart.modelview * Scale(kCubeSize); }
mat4 StartFullview() { return kStart.persp * StartModelview(); }

// Equation 9-1 with the demo's light: ambient .1, two-sided diffuse, d^50 (the demo's shader).
float Intensity(vec3 eyeNormal) {
    float d = std::abs(dot(normalize(eyeNormal), normalize(kLightVec)));
    return std::min(1.f, .1f + d + std::pow(d, 50.f));
}

struct FaceSamples {
    int face;
    vec3 eyeNormal;
    std::vector<Rgb> pixels;  // at the centre and 80% of the way to each corner
};

// Samples each face that faces the eye in the starting view, in the viewport starting at x0.
std::vector<FaceSamples> SampleVisibleFaces(const Image &image, int x0) {
    std::vector<FaceSamples> result;
    mat4 modelview = StartModelview(), fullview = StartFullview();
    std::vector<cube::Vertex> vertices = FacetedVertices();
    for (int f = 0; f < nFaces; f++) {
        vec3 centre = (points[faces[f][0]] + points[faces[f][2]]) * .5f;
        vec3 eyeCentre = Vec3(modelview * vec4(centre, 1));
        vec3 eyeNormal = Vec3(modelview * vec4(vertices[4 * f].normal, 0));
        if (dot(eyeNormal, -eyeCentre) <= 0) continue;  // faces away
        FaceSamples s{f, eyeNormal, {}};
        std::vector<vec3> where{centre};
        for (int k = 0; k < 4; k++) where.push_back(lerp(centre, points[faces[f][k]], .8f));
        for (vec3 p : where) {
            vec2 px = ScreenPoint(p, fullview, W / 2, H);
            s.pixels.push_back(Pixel(image, x0 + int(px.x), int(px.y)));
        }
        result.push_back(s);
    }
    return result;
}

// Largest channel difference among a face's samples.
int Spread(const std::vector<Rgb> &pixels) {
    int spread = 0;
    for (Rgb a : pixels)
        for (Rgb b : pixels)
            spread = std::max({spread, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
    return spread;
}

// Sum of the channels over the viewport starting at x0 (width W/2).
long Brightness(const Image &image, int x0) {
    long sum = 0;
    for (int y = 0; y < H; y++)
        for (int x = x0; x < x0 + W / 2; x++) {
            Rgb p = Pixel(image, x, y);
            sum += p.r + p.g + p.b;
        }
    return sum;
}

// Figure 9-4 / bonus 1: the right cube is the lit *colourful* faceted cube, not a white one.
PROBE_TEST("faceted-cube", FacetedCubeRightIsLitColourful) {
    Image image = Render("faceted-cube", "", W, H, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<FaceSamples> visible = SampleVisibleFaces(image, W / 2);
    ASSERT_EQ(visible.size(), 3u) << "three faces of the turned cube show";
    for (const FaceSamples &f : visible) {
        EXPECT_GT(Spread(f.pixels), 60) << "face " << f.face << " should vary in colour";
        // Toward each corner, that corner's colour times the face's light (equation 9-1).
        float light = Intensity(f.eyeNormal);
        for (int k = 0; k < 4; k++) {
            vec3 c = colors[faces[f.face][k]] * light * 255.f;
            Rgb p = f.pixels[1 + k];
            EXPECT_TRUE(Near(p, int(c.x), int(c.y), int(c.z), 80))
                << "face " << f.face << " corner " << k << ": " << p.r << " " << p.g << " " << p.b
                << ", expected " << c.x << " " << c.y << " " << c.z;
        }
    }
}

// Figure 9-4, left: the original colourful cube, unlit, each corner its own colour unscaled; the
// same geometry as the right one, brighter without the light's dimming.
TEST(Probe, FacetedCubeLeftIsTheOriginalCube) {
    Image image = Render("faceted-cube", "", W, H, 1);
    ASSERT_FALSE(image.Empty());
    for (const FaceSamples &f : SampleVisibleFaces(image, 0)) {
        EXPECT_GT(Spread(f.pixels), 60) << "face " << f.face << " should vary in colour";
        for (int k = 0; k < 4; k++) {
            vec3 c = colors[faces[f.face][k]] * 255.f;
            EXPECT_TRUE(Near(f.pixels[1 + k], int(c.x), int(c.y), int(c.z), 80))
                << "face " << f.face << " corner " << k;
        }
    }
    EXPECT_EQ(Left(image).count, Right(image).count);
    EXPECT_GT(Brightness(image, 0), Brightness(image, W / 2) + 10000);
}

// Bonus 2 in one colour: each visible face of the right cube has one grey shade, the one
// equation 9-1 gives for its normal and the light.
TEST(Probe, FacetedCubeOneColourFacesHaveOneShadeEach) {
    Image image = Render("faceted-cube", "one-colour", W, H, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<FaceSamples> visible = SampleVisibleFaces(image, W / 2);
    ASSERT_EQ(visible.size(), 3u) << "three faces of the turned cube show";
    std::vector<int> shades;
    for (const FaceSamples &f : visible) {
        EXPECT_LE(Spread(f.pixels), 2) << "face " << f.face << " is not one shade";
        // One colour (white) times the light: grey at the intensity equation 9-1 predicts.
        Rgb p = f.pixels[0];
        int expected = int(std::round(255 * Intensity(f.eyeNormal)));
        EXPECT_TRUE(Near(p, expected, expected, expected, 3))
            << "face " << f.face << ": " << p.r << " " << p.g << " " << p.b << ", expected " << expected;
        shades.push_back(p.r);
    }
    // Faces at different angles to the light differ.
    for (size_t i = 0; i < shades.size(); i++)
        for (size_t j = i + 1; j < shades.size(); j++) EXPECT_GT(std::abs(shades[i] - shades[j]), 20);
}

// How many pixels of the viewport starting at x0 (width W/2) have each colour, background left out.
std::map<int, int> Histogram(const Image &image, int x0) {
    std::map<int, int> counts;
    Rgb bg = Background(image);
    for (int y = 0; y < image.height; y++)
        for (int x = x0; x < x0 + image.width / 2; x++)
            if (Rgb p = Pixel(image, x, y); IsShape(p, bg)) counts[(p.r << 16) | (p.g << 8) | p.b]++;
    return counts;
}

// Fraction of the shape's pixels taken by its n most common colours.
double TopShare(const std::map<int, int> &counts, int n) {
    std::vector<int> c;
    int total = 0;
    for (auto [colour, k] : counts) c.push_back(k), total += k;
    std::sort(c.rbegin(), c.rend());
    int top = 0;
    for (int i = 0; i < n && i < int(c.size()); i++) top += c[i];
    return total ? double(top) / total : 0;
}

// Bonus 2 flat-shaded: the right cube shows one colour per face; the left is unchanged.
TEST(Probe, FacetedCubeFlatVariantHasOneColourPerFace) {
    Image smooth = Render("faceted-cube", "", W, H, 1), flat = Render("faceted-cube", "flat", W, H, 1);
    ASSERT_FALSE(flat.Empty());
    // Smooth, the colourful cube has many colours; flat, three faces show three colours.
    EXPECT_LT(TopShare(Histogram(smooth, W / 2), 3), .3);
    EXPECT_GT(TopShare(Histogram(flat, W / 2), 3), .9);  // the rest: anti-aliased edges
    for (const FaceSamples &f : SampleVisibleFaces(flat, W / 2)) {
        EXPECT_LE(Spread(f.pixels), 2) << "flat face " << f.face;
        // The face's first corner that is not black, times the face's light.
        vec3 c = colors[faces[f.face][0]];
        if (c == vec3(0, 0, 0)) c = colors[faces[f.face][1]];
        c = c * Intensity(f.eyeNormal) * 255.f;
        EXPECT_TRUE(Near(f.pixels[0], int(c.x), int(c.y), int(c.z), 3)) << "flat face " << f.face;
    }
    // The left viewport is the same original cube in every variant.
    Image oneColour = Render("faceted-cube", "one-colour", W, H, 1);
    EXPECT_EQ(Right(smooth).count, Right(flat).count);
    EXPECT_EQ(Histogram(smooth, 0), Histogram(flat, 0));
    EXPECT_EQ(Histogram(smooth, 0), Histogram(oneColour, 0));
}

TEST(Probe, FacetedCubeCameraDragAndWheel) {
    Image still = Render("faceted-cube", "one-colour", W, H, 1);
    Image turned = Render("faceted-cube", "one-colour", W, H, 1, Drag(128 + 256, 128, 60, 30));
    ASSERT_FALSE(turned.Empty());
    EXPECT_GT(MeanDifference(still, turned), .5);
    // Turned, the faces meet the light at other angles but each still has one shade.
    EXPECT_GT(TopShare(Histogram(turned, W / 2), 3), .9);
    EXPECT_NE(Histogram(turned, W / 2), Histogram(still, W / 2));
    // The wheel dollies the cube nearer.
    Image nearer = Render("faceted-cube", "one-colour", W, H, 1, "0.1 wheel 1; 0.2 wheel 1");
    EXPECT_GT(Right(nearer).count, Right(still).count * 1.3);
    EXPECT_GT(Left(nearer).count, Left(still).count * 1.3);
}

}  // namespace
}  // namespace abinitio::test
