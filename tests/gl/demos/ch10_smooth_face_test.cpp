// Probes of smooth-face (sec 10.2): a skin-coloured face of plausible size with a highlight; no
// crease down the mid-line (while the duplicated-midline variant has one, figure 10-10); the creases
// variant changes the shading only at the upper lip and the sides of the nose.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Embedded.h"
#include "abinitio/MeshBasics.h"
#include "kit/SmoothFaceScene.h"
#include "probes/Geometry.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kFaceSize = 400;

// Skin: red over green over blue, and warm (the background is a cool grey-blue).
bool IsSkin(Rgb p) { return p.r > 60 && p.r > p.g && p.g > p.b && p.r - p.b > 35; }

// The full face as the demo builds it (reflected about x = 0, unit size) and where the demo's initial
// view (kit/SmoothFaceScene.h) puts its points; FaceBoundsMatchView checks they are where it draws.
struct Face {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    std::vector<bool> lipCrease;  // per crease edge: upper lip (else a side of the nose)
    std::vector<vec2> screen;     // pixel position of each point
    std::vector<int> midline;     // points on x = 0, top to bottom
    Face() {
        std::string error;
        const char *text = EmbeddedText("face.txt");
        EXPECT_TRUE(text && ReadFaceData(text, points, triangles, creases, &error)) << error;
        ReflectHalf(points, triangles, 0, 1e-3f, &creases);
        // the upper-lip line lies below the nose (data units are millimetres, the nose ends at y = -24)
        for (int2 e : creases) lipCrease.push_back(points[e.i1].y < -30 && points[e.i2].y < -30);
        for (int i = 0; i < int(points.size()); i++)
            if (points[i].x == 0) midline.push_back(i);
        std::sort(midline.begin(), midline.end(), [this](int a, int b) { return points[a].y > points[b].y; });
        SetUnitSize(points);
        Camera camera = kit::smooth_face_scene::StartCamera(kFaceSize, kFaceSize);
        for (vec3 p : points) screen.push_back(ScreenPoint(p, camera.fullview, kFaceSize, kFaceSize));
    }
};

const Face &TheFace() {
    static Face face;
    return face;
}

PROBE_TEST("smooth-face", FaceIsSkinColouredAndOfPlausibleSize) {
    Image image = Render("smooth-face", "", kFaceSize, kFaceSize);
    ASSERT_FALSE(image.Empty());
    int skin = 0;
    for (int y = 0; y < kFaceSize; y++)
        for (int x = 0; x < kFaceSize; x++) skin += IsSkin(Pixel(image, x, y));
    double fraction = double(skin) / (kFaceSize * kFaceSize);
    EXPECT_GT(fraction, .2) << "the face is too small or not skin coloured";
    EXPECT_LT(fraction, .6) << "the face fills too much of the window";
    EXPECT_FALSE(IsSkin(Pixel(image, 5, 5))) << "the background is skin coloured";
}

// The skin's bounding box is where the test's copy of the view puts the face's points, so the
// geometric probes below look where the face really is.
TEST(Probe, FaceBoundsMatchView) {
    Image image = Render("smooth-face", "", kFaceSize, kFaceSize);
    ASSERT_FALSE(image.Empty());
    int x0 = kFaceSize, x1 = -1, y0 = kFaceSize, y1 = -1;
    for (int y = 0; y < kFaceSize; y++)
        for (int x = 0; x < kFaceSize; x++)
            if (IsSkin(Pixel(image, x, y)))
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    float px0 = 1e9f, px1 = -1e9f, py0 = 1e9f, py1 = -1e9f;
    for (vec2 s : TheFace().screen)
        px0 = std::min(px0, s.x), px1 = std::max(px1, s.x), py0 = std::min(py0, s.y),
        py1 = std::max(py1, s.y);
    EXPECT_NEAR(x0, px0, 4);
    EXPECT_NEAR(x1, px1, 4);
    EXPECT_NEAR(y0, py0, 4);
    EXPECT_NEAR(y1, py1, 4);
}

PROBE_TEST("smooth-face", FaceHasSmallSpecularHighlight) {
    Image image = Render("smooth-face", "", kFaceSize, kFaceSize);
    ASSERT_FALSE(image.Empty());
    int skin = 0, highlight = 0;
    for (int y = 0; y < kFaceSize; y++)
        for (int x = 0; x < kFaceSize; x++) {
            Rgb p = Pixel(image, x, y);
            skin += IsSkin(p);
            highlight += std::min({p.r, p.g, p.b}) > 215;  // the white of the light over the skin
        }
    EXPECT_GT(highlight, 10) << "no specular highlight";
    EXPECT_LT(highlight, skin / 20) << "the highlight should be small: a sharp specular";
}

// Per row crossing the mid-line's projection: the largest brightness step between the pixels that
// straddle the line, and the largest step a few pixels to either side. A crease is a step in shade
// where the normals jump; smooth shading keeps the step at the line like those beside it.
struct MidlineSteps {
    int rows = 0, creaseRows = 0;
};

MidlineSteps MeasureMidline(const Image &image) {
    const Face &face = TheFace();
    MidlineSteps m;
    for (size_t i = 0; i + 1 < face.midline.size(); i++) {
        vec2 a = face.screen[face.midline[i]], b = face.screen[face.midline[i + 1]];
        for (int y = int(std::ceil(b.y)); y <= int(a.y); y++) {
            float xm = a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y);
            int x = int(std::floor(xm));
            auto step = [&](int u) {
                return std::fabs(Luminance(Pixel(image, u + 1, y)) - Luminance(Pixel(image, u, y)));
            };
            if (!IsSkin(Pixel(image, x - 9, y)) || !IsSkin(Pixel(image, x + 10, y))) continue;
            float across = std::max({step(x - 1), step(x), step(x + 1)}), beside = 0;
            for (int d = 3; d <= 8; d++) beside = std::max({beside, step(x - d), step(x + d)});
            m.rows++;
            m.creaseRows += across > 2 * beside + 4;
        }
    }
    return m;
}

PROBE_TEST("smooth-face", FaceNoMidlineCrease) {
    Image image = Render("smooth-face", "", kFaceSize, kFaceSize);
    ASSERT_FALSE(image.Empty());
    MidlineSteps m = MeasureMidline(image);
    EXPECT_GT(m.rows, 150) << "too few rows cross the mid-line";
    std::printf("smooth: %d of %d rows step at the mid-line\n", m.creaseRows, m.rows);
    EXPECT_LT(m.creaseRows, m.rows / 20) << "a step in shade along the mid-line (of " << m.rows << " rows)";
}

// The same measure finds the crease of figure 10-10 when the mid-line vertices are duplicated.
PROBE_TEST("smooth-face", FaceDuplicatedMidlineShowsCrease) {
    Image image = Render("smooth-face", "duplicated-midline", kFaceSize, kFaceSize);
    ASSERT_FALSE(image.Empty());
    MidlineSteps m = MeasureMidline(image);
    EXPECT_GT(m.rows, 150);
    std::printf("duplicated: %d of %d rows step at the mid-line\n", m.creaseRows, m.rows);
    EXPECT_GT(m.creaseRows, m.rows / 3) << "no crease along the mid-line (of " << m.rows << " rows)";
}

// Where a variant's picture differs from the smooth face's: how many pixels, how many lie away from
// the triangles around crease points (splitting changes only those points' normals, so only their
// triangles may look different), and how many lie along the upper-lip and nose-side crease edges.
struct CreaseChanges {
    int changed = 0, far = 0, nearLip = 0, nearNose = 0;
};

CreaseChanges CompareWithSmooth(const std::string &variant) {
    CreaseChanges c;
    Image smooth = Render("smooth-face", "", kFaceSize, kFaceSize);
    Image other = Render("smooth-face", variant, kFaceSize, kFaceSize);
    if (smooth.Empty() || other.Empty()) return c;
    const Face &face = TheFace();
    std::vector<bool> onCrease(face.points.size(), false);
    for (int2 e : face.creases) onCrease[e.i1] = onCrease[e.i2] = true;
    std::vector<int3> near;
    for (int3 t : face.triangles)
        if (onCrease[t.i1] || onCrease[t.i2] || onCrease[t.i3]) near.push_back(t);
    for (int y = 0; y < kFaceSize; y++)
        for (int x = 0; x < kFaceSize; x++) {
            if (Distance(Pixel(smooth, x, y), Pixel(other, x, y)) <= 6) continue;
            c.changed++;
            vec2 q(x + .5f, y + .5f);
            float d = 1e9f;
            for (int3 t : near)
                d = std::min(d, TriangleDistance(q, face.screen[t.i1], face.screen[t.i2], face.screen[t.i3]));
            c.far += d > 1.5f;
            for (size_t i = 0; i < face.creases.size(); i++) {
                int2 e = face.creases[i];
                if (SegmentDistance(q, face.screen[e.i1], face.screen[e.i2]) < 3) {
                    (face.lipCrease[i] ? c.nearLip : c.nearNose)++;
                    break;
                }
            }
        }
    std::printf("%s vs smooth: %d pixels changed, %d far from creases, %d along the lip, %d along the nose\n",
                variant.c_str(), c.changed, c.far, c.nearLip, c.nearNose);
    return c;
}

PROBE_TEST("smooth-face", FaceCreasesOnlyAtLipAndNose) {
    CreaseChanges c = CompareWithSmooth("creases");
    EXPECT_GT(c.changed, 200) << "the creases variant looks like the smooth face";
    EXPECT_EQ(c.far, 0) << "pixels changed away from the triangles at the crease edges";
    EXPECT_GT(c.nearLip, 100) << "no sharp crease along the upper lip";
    EXPECT_GT(c.nearNose, 200) << "no sharp crease along the sides of the nose";
}

// The same measure notices changes elsewhere: the duplicated mid-line changes the shading far from
// the lip and nose creases.
TEST(Probe, FaceCreaseMeasureSeesMidlineChanges) {
    CreaseChanges c = CompareWithSmooth("duplicated-midline");
    EXPECT_GT(c.far, 100);
}

}  // namespace
}  // namespace abinitio::test
