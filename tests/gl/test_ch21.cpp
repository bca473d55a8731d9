// Probes of chapter 21 (quaternions): the arcball's circle and drag arc are drawn, and a horizontal
// drag through the ball's centre turns the cow about the view's y axis by the angle between the two
// sphere vectors (the axis tips land where that rotation, computed here from geometry, puts them);
// (euler-vs-quaternion: tests/gl/demos/ch21_euler_vs_quaternion_test.cpp); in arcball-meshes a rotating drag
// on one mesh changes only that mesh, draws the drag's arc on that mesh's ball while the button is down (as
// the arcball demo does), and a drag on a centre dot moves only that mesh's origin.
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Quaternion.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
const mat4 kPersp = Perspective(30, 1, .1f, 100);

bool IsRed(Rgb p) { return p.r > 200 && p.g < 60 && p.b < 60; }
bool IsGreen(Rgb p) { return p.g > 200 && p.r < 60 && p.b < 60; }
bool IsBlue(Rgb p) { return p.b > 200 && p.r < 60 && p.g < 60; }

struct Blob {
    int count = 0;
    vec2 centre;
};
// Centroid and count of the pixels that pass the test, in the rectangle [x0, x1) x [y0, y1).
template <typename F>
Blob Find(const Image &image, F test, int x0 = 0, int x1 = kSize, int y0 = 0, int y1 = kSize) {
    Blob blob;
    double sx = 0, sy = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            if (test(Pixel(image, x, y))) blob.count++, sx += x, sy += y;
    if (blob.count) blob.centre = vec2(float(sx / blob.count), float(sy / blob.count));
    return blob;
}
// Mean channel difference over a rectangle, or over the disk of radius r about c when r > 0.
double RegionDifference(const Image &a, const Image &b, int x0, int x1, int y0, int y1, vec2 c = {},
                        float r = 0) {
    double sum = 0;
    int n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            if (r > 0 && length(vec2(float(x), float(y)) - c) > r) continue;
            sum += Distance(Pixel(a, x, y), Pixel(b, x, y)) / 3.0, n++;
        }
    return n ? sum / n : 0;
}
vec2 Screen(vec3 p, const mat4 &view) { return ScreenPoint(p, kPersp * view, kSize, kSize); }

// ---------------------------------------------------------------- arcball
// The demo's view, starting orientation, axis length and ball (demos/ch21_arcball.cpp).
const mat4 kArcballView = Translate(0, 0, -5.5f);
const mat4 kArcballStart = RotateX(15) * RotateY(145);
constexpr float kAxis = 1.25f, kBallRadius = .4f * kSize;
const vec2 kCentre(kSize / 2.f, kSize / 2.f);

vec2 AxisTip(const mat4 &rotation, int i) {
    vec4 a(0, 0, 0, 1);
    a[i] = kAxis;
    return Screen(Vec3(rotation * a), kArcballView);
}

// Fraction of 360 samples on the circle of radius r about the centre that have the outline's colour.
double OnCircle(const Image &image, float r) {
    int hits = 0;
    for (int i = 0; i < 360; i++) {
        float a = Radians(float(i));
        vec2 p = kCentre + r * vec2(std::cos(a), std::sin(a));
        // The line is 2 pixels wide and anti-aliased: the nearest pixel to its centre within 1 of p.
        bool hit = false;
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++)
                hit |= Near(Pixel(image, int(std::lround(p.x)) + dx, int(std::lround(p.y)) + dy), 217, 217,
                            217, 30);
        hits += hit;
    }
    return hits / 360.;
}

PROBE_TEST("arcball", ArcballCircleIsDrawn) {
    Image image = Render("arcball", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    EXPECT_GT(OnCircle(image, kBallRadius), .9) << "the ball's outline is missing";
    EXPECT_LT(OnCircle(image, kBallRadius - 12), .2) << "the outline is not where the ball is";
    EXPECT_LT(OnCircle(image, kBallRadius + 12), .2);
}

PROBE_TEST("arcball", ArcballHorizontalDragTurnsAboutViewY) {
    vec2 from(140, 200), to(260, 200);
    // Both sphere vectors lie in the view's xz plane, so the axis is y and the angle twice asin(60/160).
    float angle = Degrees(2 * std::asin(60 / kBallRadius));
    mat4 expected = RotateY(angle) * kArcballStart;
    Image image = Render("arcball", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    bool (*tests[3])(Rgb) = {IsRed, IsGreen, IsBlue};
    for (int i = 0; i < 3; i++) {
        Blob tip = Find(image, tests[i]);
        vec2 want = AxisTip(expected, i);
        EXPECT_GT(tip.count, 40) << "axis " << i << " tip missing";
        EXPECT_NEAR(tip.centre.x, want.x, 1.5) << "axis " << i;
        EXPECT_NEAR(tip.centre.y, want.y, 1.5) << "axis " << i;
    }
    ASSERT_GT(length(AxisTip(expected, 0) - AxisTip(kArcballStart, 0)), 30) << "the drag should turn the cow";
    // An unturned render has the red tip where it started.
    Image still = Render("arcball", "", kSize, kSize, 1);
    Blob red = Find(still, IsRed);
    EXPECT_NEAR(red.centre.x, AxisTip(kArcballStart, 0).x, 1.5);
}

PROBE_TEST("arcball", ArcballArcIsDrawnDuringDrag) {
    Image dragging = Render("arcball", "", kSize, kSize, 1, DragScript({140, 200}, {260, 200}, "", false));
    Image still = Render("arcball", "", kSize, kSize, 1);
    ASSERT_FALSE(dragging.Empty());
    // The arc from (-60, 0, 148)/160 to (60, 0, 148)/160 passes the ball's front pole, the centre.
    for (int x : {170, 200, 230}) EXPECT_TRUE(Near(Pixel(dragging, x, 200), 255, 204, 0, 40)) << x;
    EXPECT_FALSE(Near(Pixel(still, 200, 200), 255, 204, 0, 40)) << "the arc shows with no drag";
}

// ---------------------------------------------------------------- arcball-meshes
const mat4 kMeshesView = Translate(0, 0, -6);
const vec3 kOrigins[3] = {{-1.1f, 0, 0}, {0, 0, 0}, {1.1f, 0, 0}};
vec2 OriginPx(int i) { return Screen(kOrigins[i], kMeshesView); }

PROBE_TEST("arcball-meshes", ArcballMeshesRotateDragTurnsOnlyThatMesh) {
    vec2 c = OriginPx(1);
    Image before = Render("arcball-meshes", "", kSize, kSize, 1);
    Image after = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(c + vec2(30, 0), c + vec2(0, 40)));
    ASSERT_FALSE(after.Empty());
    vec2 l = OriginPx(0), r = OriginPx(2);
    // Inside the box's ball (its circle is about 69 pixels out) the box turned; the others did not.
    EXPECT_GT(RegionDifference(before, after, int(c.x) - 60, int(c.x) + 60, 140, 260, c, 55), 5)
        << "the box did not turn";
    EXPECT_LT(RegionDifference(before, after, int(l.x) - 60, int(l.x) + 60, 130, 270), .01)
        << "the cow changed";
    EXPECT_LT(RegionDifference(before, after, int(r.x) - 60, int(r.x) + 60, 130, 270), .01)
        << "the ball changed";
    Blob dot = Find(after, IsGreen);
    EXPECT_NEAR(dot.centre.x, c.x, 1) << "a rotation keeps the box's centre";
    EXPECT_NEAR(dot.centre.y, c.y, 1);
}

// The mesh's arcball radius in pixels: its world ball (.55) projected at its origin's depth.
float MeshBallRadius(int i) {
    return length(Screen(kOrigins[i] + vec3(.55f, 0, 0), kMeshesView) - OriginPx(i));
}
// The demo's sphere vector under the mouse for the ball of radius r about c (inside the circle).
vec3 SphereV(vec2 mouse, vec2 c, float r) {
    vec2 d = (mouse - c) / r;
    return vec3(d, std::sqrt(std::max(0.f, 1 - dot(d, d))));
}

PROBE_TEST("arcball-meshes", ArcballMeshesArcIsDrawnDuringDrag) {
    vec2 c = OriginPx(1), from = c + vec2(30, 0), to = c + vec2(0, 40);
    float r = MeshBallRadius(1);
    Image dragging = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(from, to, "", false));
    Image released = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(dragging.Empty());
    vec3 v1 = SphereV(from, c, r), v2 = SphereV(to, c, r);
    auto yellow = [](Rgb p) { return Near(p, 255, 204, 0, 40); };
    // Points along the great-circle arc between the two sphere vectors, seen from the front, from its
    // down end (a dot; the mouse end is a ring, hollow at its centre).
    for (float s : {0.f, .25f, .5f, .75f}) {
        vec3 v = normalize((1 - s) * v1 + s * v2);
        vec2 p = c + r * vec2(v.x, v.y);
        int x = int(std::lround(p.x)), y = int(std::lround(p.y));
        EXPECT_TRUE(yellow(Pixel(dragging, x, y))) << "no arc at s = " << s << " (" << x << ", " << y << ")";
        EXPECT_FALSE(yellow(Pixel(released, x, y))) << "the arc stays after the button is up, s = " << s;
    }
    // The arc lies on the box's ball: nothing yellow outside its circle.
    Blob arc = Find(dragging, yellow);
    EXPECT_GT(arc.count, 100) << "the arc is missing";
    EXPECT_EQ(Find(dragging, yellow, 0, int(c.x - r) - 8).count, 0) << "yellow left of the box's ball";
    EXPECT_EQ(Find(dragging, yellow, int(c.x + r) + 8).count, 0) << "yellow right of the box's ball";
}

PROBE_TEST("arcball-meshes", ArcballMeshesDotDragMovesOnlyThatMesh) {
    vec2 from = OriginPx(2), to = vec2(300, 320);
    Image before = Render("arcball-meshes", "", kSize, kSize, 1);
    Image after = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(after.Empty());
    Blob blue = Find(after, IsBlue), red = Find(after, IsRed), green = Find(after, IsGreen);
    EXPECT_GT(blue.count, 40);
    EXPECT_NEAR(blue.centre.x, to.x, 1.5) << "the ball did not follow the Mover";
    EXPECT_NEAR(blue.centre.y, to.y, 1.5);
    EXPECT_NEAR(red.centre.x, OriginPx(0).x, 1);
    EXPECT_NEAR(green.centre.x, OriginPx(1).x, 1);
    vec2 l = OriginPx(0);
    EXPECT_LT(RegionDifference(before, after, int(l.x) - 60, int(l.x) + 60, 130, 270), .01)
        << "the cow changed";
    // The ball left its old place: the background shows there now.
    EXPECT_TRUE(Near(Pixel(after, int(from.x), int(from.y) - 20), 46, 51, 61, 6));
}

}  // namespace
}  // namespace abinitio::test
