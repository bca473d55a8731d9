// Probes of arcball (secs 21.6-21.7): the arcball's circle and drag arc are drawn, and a horizontal
// drag through the ball's centre turns the cow about the view's y axis by the angle between the two
// sphere vectors (the axis tips land where that rotation, computed here from geometry, puts them).
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/ArcballScene.h"
#include "probes/Geometry.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;
// Where the demo's perspective and the view put a point.
vec2 Screen(vec3 p, const mat4 &view) { return ViewPixel(p, view, kSize); }

using namespace abinitio::kit::arcball_scene;

constexpr float kBallRadius = kBallFraction * kSize;
const vec2 kCentre(kSize / 2.f, kSize / 2.f);

vec2 AxisTip(const mat4 &rotation, int i) {
    vec4 a(0, 0, 0, 1);
    a[i] = kAxisLength;
    return Screen(Vec3(rotation * a), kView);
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
    mat4 expected = RotateY(angle) * kStart;
    Image image = Render("arcball", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    bool (*tests[3])(Rgb) = {IsRed, IsGreen, IsBlue};
    for (int i = 0; i < 3; i++) {
        Blob tip = FindBlob(image, tests[i]);
        vec2 want = AxisTip(expected, i);
        EXPECT_GT(tip.count, 40) << "axis " << i << " tip missing";
        EXPECT_NEAR(tip.centre.x, want.x, 1.5) << "axis " << i;
        EXPECT_NEAR(tip.centre.y, want.y, 1.5) << "axis " << i;
    }
    ASSERT_GT(length(AxisTip(expected, 0) - AxisTip(kStart, 0)), 30) << "the drag should turn the cow";
    // An unturned render has the red tip where it started.
    Image still = Render("arcball", "", kSize, kSize, 1);
    Blob red = FindBlob(still, IsRed);
    EXPECT_NEAR(red.centre.x, AxisTip(kStart, 0).x, 1.5);
}

PROBE_TEST("arcball", ArcballArcIsDrawnDuringDrag) {
    Image dragging = Render("arcball", "", kSize, kSize, 1, DragScript({140, 200}, {260, 200}, "", false));
    Image still = Render("arcball", "", kSize, kSize, 1);
    ASSERT_FALSE(dragging.Empty());
    // The arc from (-60, 0, 148)/160 to (60, 0, 148)/160 passes the ball's front pole, the centre.
    for (int x : {170, 200, 230}) EXPECT_TRUE(Near(Pixel(dragging, x, 200), 255, 204, 0, 40)) << x;
    EXPECT_FALSE(Near(Pixel(still, 200, 200), 255, 204, 0, 40)) << "the arc shows with no drag";
}

}  // namespace
}  // namespace abinitio::test
