// Probes of chapter 12's pictures. textured-triangle: texels land where the uvs say — at points across
// the triangle the pixel is the texel of the UV test image (and of the photo) at the interpolated uv,
// for the book's uvs and for the variants' changed uvs and shape, and not at a wrong mapping's texel.
// textured-face: with lighting off, the texel under each visible vertex is the one textureTransform
// (moved by X, Y and scaled by S) predicts; one-sided: the back is plain, the front textured.
// textured-cube: highlights tinted red, green and blue, missing without highlights. numbers: red label
// pixels lie just beside the projected vertices, every vertex has its label, and none lie elsewhere.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "kit/Cube.h"
#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Embedded.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/Texture.h"

namespace abinitio::test {
using namespace abinitio::kit;
namespace {

constexpr int kSize = 400;

bool Inside(const Image &image, vec2 s, int margin = 0) {
    return s.x >= margin && s.y >= margin && s.x < image.width - margin && s.y < image.height - margin;
}

// An image asset read as the demos' LoadTexture reads it (bottom row first, so row 0 is v = 0).
const Image &Asset(const std::string &name) {
    static std::vector<std::pair<std::string, Image>> cache;
    for (auto &c : cache)
        if (c.first == name) return c.second;
    Image image;
    std::string error;
    EXPECT_TRUE(ReadImage(FindAsset("textures/" + name), image, &error)) << error;
    cache.push_back({name, image});
    return cache.back().second;
}

Rgb Texel(const Image &t, int x, int y) {
    x = std::clamp(x, 0, t.width - 1), y = std::clamp(y, 0, t.height - 1);
    const uint8_t *p = t.At(x, y);
    return {p[0], p[1], p[2]};
}

// The texel at uv (repeating, as GL_REPEAT does), and whether the texture is the same all around it
// within radius texels, so that filtering and a fraction of a pixel's error cannot change the colour.
bool UniformTexel(const Image &t, vec2 uv, int radius, Rgb &texel) {
    float u = uv.x - std::floor(uv.x), v = uv.y - std::floor(uv.y);
    int x = int(u * t.width), y = int(v * t.height);
    if (x < radius || y < radius || x >= t.width - radius || y >= t.height - radius) return false;
    texel = Texel(t, x, y);
    for (int dy = -radius; dy <= radius; dy += 2)
        for (int dx = -radius; dx <= radius; dx += 2)
            if (Distance(Texel(t, x + dx, y + dy), texel) > 12) return false;
    return true;
}

// Of the probe points whose texel is uniform, how many pixels show that texel.
struct Matches {
    int checked = 0, matched = 0;
    double Fraction() const { return checked ? double(matched) / checked : 0; }
};

// ---- textured-triangle ----

// The demo's triangles and uvs (TexturedTriangle in ch12_textured_triangle.cpp) and its initial view.
const vec3 bookPoints[] = {{-.4f, -.5f, 0}, {-.1f, .8f, 0}, {.6f, -.5f, 0}};
const vec3 movedPoints[] = {{-.4f, -.5f, 0}, {.5f, .8f, 0}, {.6f, -.5f, 0}};
const vec2 bookUvs[] = {{0, 0}, {0, 1}, {1, 1}};
const vec2 changedUvs[] = {{0, 1}, {1, 1}, {1, 0}};

mat4 TriangleView() { return Camera(kSize, kSize, vec3(0, 0, 0), vec3(-.1f, -.15f, -3), 30).fullview; }

// Compares the image with texture t mapped by uvs onto the triangle pts, at barycentric grid points.
Matches CompareTriangle(const Image &image, const Image &t, const vec3 *pts, const vec2 *uvs) {
    Matches m;
    mat4 view = TriangleView();
    const int n = 40;
    for (int i = 1; i < n; i++)
        for (int j = 1; i + j < n; j++) {
            float b1 = float(i) / n, b2 = float(j) / n, b0 = 1 - b1 - b2;
            vec3 p = pts[0] * b0 + pts[1] * b1 + pts[2] * b2;
            vec2 uv = uvs[0] * b0 + uvs[1] * b1 + uvs[2] * b2;
            vec2 s = ScreenPoint(p, view, kSize, kSize);
            Rgb texel;
            if (!Inside(image, s) || !UniformTexel(t, uv, 6, texel)) continue;
            m.checked++;
            m.matched += Distance(Pixel(image, int(s.x), int(s.y)), texel) <= 24;
        }
    return m;
}

PROBE_TEST("textured-triangle", TriangleUvTestTexelsLandWhereUvsSay) {
    const Image &uvTest = Asset("uvtest.png");
    ASSERT_FALSE(uvTest.Empty());
    struct Case {
        const char *variant;
        const vec3 *pts;
        const vec2 *uvs, *wrongUvs;
    } cases[] = {{"", bookPoints, bookUvs, changedUvs},
                 {"changed-uvs", bookPoints, changedUvs, bookUvs},
                 {"changed-shape", movedPoints, bookUvs, changedUvs}};
    for (const Case &c : cases) {
        Image image = Render("textured-triangle", c.variant, kSize, kSize, .2, "0.1 key T");
        ASSERT_FALSE(image.Empty());
        Matches right = CompareTriangle(image, uvTest, c.pts, c.uvs);
        Matches wrong = CompareTriangle(image, uvTest, c.pts, c.wrongUvs);
        Matches wrongShape =
            CompareTriangle(image, uvTest, c.pts == bookPoints ? movedPoints : bookPoints, c.uvs);
        std::printf("%s: %d of %d match; wrong uvs %d of %d; wrong shape %d of %d\n", c.variant,
                    right.matched, right.checked, wrong.matched, wrong.checked, wrongShape.matched,
                    wrongShape.checked);
        EXPECT_GT(right.checked, 200) << c.variant;
        EXPECT_GT(right.Fraction(), .97) << c.variant << ": texels are not where the uvs say";
        EXPECT_LT(wrong.Fraction(), .7) << c.variant << ": the probe cannot tell these uvs apart";
        EXPECT_LT(wrongShape.Fraction(), .8) << c.variant << ": the probe cannot tell the shapes apart";
    }
}

// The photo too: the mean colour error over the triangle against the photo at the uvs is small (the
// mipmapped image is a little blurred), and much larger against the photo upside down.
PROBE_TEST("textured-triangle", TrianglePhotoFollowsUvs) {
    const Image &photo = Asset("chelsea.png");
    ASSERT_FALSE(photo.Empty());
    Image image = Render("textured-triangle", "", kSize, kSize);
    ASSERT_FALSE(image.Empty());
    mat4 view = TriangleView();
    double right = 0, flipped = 0;
    int count = 0;
    const int n = 30;
    for (int i = 1; i < n; i++)
        for (int j = 1; i + j < n; j++) {
            float b1 = float(i) / n, b2 = float(j) / n, b0 = 1 - b1 - b2;
            vec3 p = bookPoints[0] * b0 + bookPoints[1] * b1 + bookPoints[2] * b2;
            vec2 uv = bookUvs[0] * b0 + bookUvs[1] * b1 + bookUvs[2] * b2;
            vec2 s = ScreenPoint(p, view, kSize, kSize);
            Rgb pixel = Pixel(image, int(s.x), int(s.y));
            int x = int(uv.x * (photo.width - 1)), y = int(uv.y * (photo.height - 1));
            right += Distance(pixel, Texel(photo, x, y)) / 3.;
            flipped += Distance(pixel, Texel(photo, x, photo.height - 1 - y)) / 3.;
            count++;
        }
    right /= count, flipped /= count;
    std::printf("photo: mean error %.1f at the uvs, %.1f upside down\n", right, flipped);
    EXPECT_LT(right, 12);
    EXPECT_GT(flipped, 2 * right + 10);
}

// ---- textured-face ----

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
        mat4 view = Camera(kSize, kSize, vec3(0, 20, 0), vec3(0, 0, -5), 30).fullview;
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

// Texture detail: the mean colour step between horizontally adjacent pixels on the face (a plain,
// smoothly shaded surface steps little; a photo a lot), and how many pixels it was measured on.
double Busyness(const Image &image, int *count = nullptr) {
    Rgb background = Pixel(image, 2, 2);
    double sum = 0;
    int n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 1; x + 2 < image.width; x++) {
            Rgb a = Pixel(image, x - 1, y), b = Pixel(image, x, y), c = Pixel(image, x + 1, y);
            if (Distance(a, background) < 20 || Distance(b, background) < 20 || Distance(c, background) < 20)
                continue;
            sum += Distance(a, b);
            n++;
        }
    if (count) *count = n;
    return n ? sum / n : 0;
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

// ---- textured-cube ----

PROBE_TEST("textured-cube", CubeHighlightsTintedByEachLight) {
    Image both = Render("textured-cube", "", kSize, kSize);
    Image texture = Render("textured-cube", "texture", kSize, kSize);
    Image highlights = Render("textured-cube", "highlights", kSize, kSize);
    ASSERT_FALSE(both.Empty() || texture.Empty() || highlights.Empty());
    // What the highlights add to the textured cube, per channel: one channel up, the others not.
    int tinted[3] = {0, 0, 0}, white = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb a = Pixel(both, x, y), b = Pixel(texture, x, y);
            int d[3] = {a.r - b.r, a.g - b.g, a.b - b.b};
            for (int c = 0; c < 3; c++) tinted[c] += d[c] > 50 && d[(c + 1) % 3] < 12 && d[(c + 2) % 3] < 12;
            white += d[0] > 40 && d[1] > 40 && d[2] > 40;
        }
    std::printf("highlight pixels: red %d, green %d, blue %d, white %d\n", tinted[0], tinted[1], tinted[2],
                white);
    for (int c = 0; c < 3; c++) EXPECT_GT(tinted[c], 150) << "no highlight of light colour " << c;
    EXPECT_LT(white, 50) << "white highlights: the lights should be coloured";
    // On the white cube the highlights tint it too, and the texture variant has texture detail.
    int tintedWhite[3] = {0, 0, 0};
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(highlights, x, y);
            int v[3] = {p.r, p.g, p.b};
            for (int c = 0; c < 3; c++)
                tintedWhite[c] += v[c] > v[(c + 1) % 3] + 40 && v[c] > v[(c + 2) % 3] + 40 && v[c] > 150;
        }
    for (int c = 0; c < 3; c++) EXPECT_GT(tintedWhite[c], 150) << "white cube: no highlight of colour " << c;
    EXPECT_GT(Busyness(texture), 2 * Busyness(highlights)) << "the texture variant is not textured";
}

// ---- numbers ----

// Red label pixels of an image.
bool IsLabel(Rgb p) { return p.r > 150 && p.r - p.g > 60 && p.r - p.b > 60; }

// Each red pixel's distance in boxes from a label anchor: a label starts at its point's projection
// (the left end of its baseline) and runs right for up to 2 digits at 12 pixels, up to about one em.
struct LabelCheck {
    int labelPixels = 0, stray = 0, pointsLabelled = 0, points = 0;
};

LabelCheck CheckLabels(const Image &image, const std::vector<vec3> &points, const mat4 &view) {
    LabelCheck c;
    std::vector<vec2> anchors;
    for (vec3 p : points) anchors.push_back(ScreenPoint(p, view, image.width, image.height));
    std::vector<int> perPoint(points.size(), 0);
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            if (!IsLabel(Pixel(image, x, y))) continue;
            c.labelPixels++;
            bool near = false;
            for (size_t i = 0; i < anchors.size(); i++) {
                float ox = x + .5f - anchors[i].x, oy = y + .5f - anchors[i].y;
                if (ox > -2 && ox < 18 && oy > -4 && oy < 13) {
                    near = true;
                    perPoint[i]++;
                }
            }
            c.stray += !near;
        }
    c.points = int(points.size());
    for (int n : perPoint) c.pointsLabelled += n >= 4;
    return c;
}

PROBE_TEST("numbers", NumbersBesideEveryCubeCorner) {
    Image image = Render("numbers", "cube", kSize, kSize);
    ASSERT_FALSE(image.Empty());
    std::vector<vec3> points(std::begin(cube::points), std::end(cube::points));
    LabelCheck c =
        CheckLabels(image, points, Camera(kSize, kSize, vec3(20, -30, 0), vec3(0, 0, -8), 30).fullview);
    std::printf("cube: %d label pixels, %d stray, %d of %d corners labelled\n", c.labelPixels, c.stray,
                c.pointsLabelled, c.points);
    EXPECT_GT(c.labelPixels, 8 * 10);
    EXPECT_EQ(c.stray, 0) << "red pixels far from every vertex";
    EXPECT_EQ(c.pointsLabelled, 8);
    // The same check finds misplaced labels: against the unrotated view most are stray.
    LabelCheck wrong =
        CheckLabels(image, points, Camera(kSize, kSize, vec3(0, 0, 0), vec3(0, 0, -8), 30).fullview);
    EXPECT_GT(wrong.stray, c.labelPixels / 2);
}

PROBE_TEST("numbers", NumbersBesideEveryFaceVertex) {
    Image image = Render("numbers", "", kSize, kSize);
    ASSERT_FALSE(image.Empty());
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    const char *text = EmbeddedText("face.txt");
    ASSERT_TRUE(text && ReadFaceData(text, points, triangles, creases));
    SetUnitSize(points);
    LabelCheck c =
        CheckLabels(image, points, Camera(kSize, kSize, vec3(0, 0, 0), vec3(0, 0, -4), 30).fullview);
    std::printf("face: %d label pixels, %d stray, %d of %d vertices labelled\n", c.labelPixels, c.stray,
                c.pointsLabelled, c.points);
    EXPECT_GT(c.labelPixels, c.points * 10);
    EXPECT_EQ(c.stray, 0) << "red pixels far from every vertex";
    EXPECT_GT(c.pointsLabelled, c.points * 95 / 100);
}

}  // namespace
}  // namespace abinitio::test
