// Probes of bezier-curve (sec 16.8): the curve is drawn where the CPU Bezier projects (and
// nowhere else); dragging a control point moves it where the Mover and the CPU curve predict; the dot
// is at Point(t(time)); the c2 variant moves the second curve so the joint stays C2; frenet shows
// its arrows. The curves and the dot's motion come from kit/BezierCurveScene.h, as the demo's do.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Bezier.h"
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"
#include "kit/BezierCurveScene.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
using namespace abinitio::kit::bezier_curve_scene;

// BezierCurve's initial view.
const Camera kCamera(kSize, kSize, vec3(0, 0, 0), kCameraTranslation, 30);

bool IsCurve(Rgb p) { return p.b > 150 && p.r < 90 && p.g < 150; }
bool IsDot(Rgb p) { return p.r < 60 && p.g < 60 && p.b < 60; }

vec2 Screen(vec3 p) { return ScreenPoint(p, kCamera.fullview, kSize, kSize); }

// Some pixel within r of q passes the test.
template <typename F>
bool Around(const Image &image, vec2 q, int r, F test) {
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++) {
            int x = int(std::lround(q.x)) + dx, y = int(std::lround(q.y)) + dy;
            if (x >= 0 && y >= 0 && x < image.width && y < image.height && test(Pixel(image, x, y)))
                return true;
        }
    return false;
}

// Pixel distance from q to the projected polyline of the curves.
float DistanceToCurves(vec2 q, const std::vector<Bezier> &curves) {
    float best = 1e30f;
    for (const Bezier &c : curves)
        for (int k = 0; k <= 200; k++) best = std::min(best, length(Screen(c.Point(k / 200.f)) - q));
    return best;
}

// Curve-coloured pixels farther than d from the predicted curves.
int StrayCurvePixels(const Image &image, const std::vector<Bezier> &curves, float d) {
    int stray = 0;
    for (int y = 0; y < image.height; y += 2)
        for (int x = 0; x < image.width; x += 2)
            if (IsCurve(Pixel(image, x, y)) && DistanceToCurves(vec2(float(x), float(y)), curves) > d)
                stray++;
    return stray;
}

// Where the Mover puts point p when the mouse moves from its projection to pixel to (the plane through
// p facing the head-on camera).
vec3 Dragged(vec3 p, vec2 to) {
    vec3 a, b, hit;
    ScreenLine(to.x, to.y, kCamera.modelview, kCamera.persp, kSize, kSize, a, b);
    EXPECT_TRUE(LinePlaneIntersect(a, b, p, vec3(0, 0, 1), hit));
    return hit;
}

PROBE_TEST("bezier-curve", CurveIsDrawnWhereTheCpuCurveProjects) {
    Image image = Render("bezier-curve", "", kSize, kSize, 0);
    ASSERT_FALSE(image.Empty());
    for (float t = .1f; t < .95f; t += .1f)
        EXPECT_TRUE(Around(image, Screen(kSingle.Point(t)), 2, IsCurve)) << "no curve at t " << t;
    EXPECT_LT(StrayCurvePixels(image, {kSingle}, 4), 3) << "curve colour away from the curve";
    // the control points are red disks at their projections (but the first: at time 0 the dot covers it)
    for (int i = 1; i < 4; i++)
        EXPECT_TRUE(Around(image, Screen(kSingle.p[i]), 2, [](Rgb c) { return c.r > 180 && c.g < 60; })) << i;
}

PROBE_TEST("bezier-curve", DraggingAControlPointMovesTheCurve) {
    vec2 from = Screen(kSingle.p[1]), to = from + vec2(60, -120);
    Image image = Render("bezier-curve", "", kSize, kSize, .5, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    Bezier moved = kSingle;
    moved.p[1] = Dragged(kSingle.p[1], to);
    for (float t = .1f; t < .95f; t += .1f)
        EXPECT_TRUE(Around(image, Screen(moved.Point(t)), 2, IsCurve)) << "no moved curve at t " << t;
    EXPECT_LT(StrayCurvePixels(image, {moved}, 4), 3) << "curve pixels where the moved curve is not";
    // and the old curve is gone where the two differ
    int oldSeen = 0, differ = 0;
    for (float t = .1f; t < .5f; t += .05f) {
        vec2 q = Screen(kSingle.Point(t));
        if (DistanceToCurves(q, {moved}) < 8) continue;
        differ++;
        oldSeen += Around(image, q, 1, IsCurve);
    }
    EXPECT_GT(differ, 3);
    EXPECT_EQ(oldSeen, 0);
}

PROBE_TEST("bezier-curve", DotMovesBackAndForthAlongTheCurve) {
    for (double time : {.5, 1.5, 3.}) {
        Image image = Render("bezier-curve", "", kSize, kSize, time);
        ASSERT_FALSE(image.Empty());
        vec2 q = Screen(kSingle.Point(DotParameter(time)));
        EXPECT_TRUE(IsDot(Pixel(image, int(q.x), int(q.y)))) << "no dot at time " << time;
        // and not at the other times' places
        for (double other : {.5, 1.5}) {
            vec2 o = Screen(kSingle.Point(DotParameter(other)));
            if (length(o - q) > 20) {
                EXPECT_FALSE(Around(image, o, 3, IsDot)) << "dot at time " << other;
            }
        }
    }
}

PROBE_TEST("bezier-curve", C2VariantKeepsTheJointSmoothAfterADrag) {
    Bezier a = kFirstOfTwo, b(kFirstOfTwo.p[3], vec3(0, 0, 0), vec3(0, 0, 0), kLastOfTwo);
    JoinC2(a, b, 2);
    Image before = Render("bezier-curve", "c2", kSize, kSize, 0);
    EXPECT_LT(StrayCurvePixels(before, {a, b}, 4), 3);
    // drag the first curve's third point (next to the joint) toward the joint
    vec2 from = Screen(a.p[2]), to = from + vec2(30, -25);
    Image image = Render("bezier-curve", "c2", kSize, kSize, 0.5, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    Bezier a2 = a, b2 = b;
    a2.p[2] = Dragged(a.p[2], to);
    ASSERT_TRUE(JoinC2(a2, b2, 2));
    EXPECT_LT(length(a2.Velocity(1) - b2.Velocity(0)), 1e-4f);
    EXPECT_LT(length(a2.Acceleration(1) - b2.Acceleration(0)), 1e-4f);
    // the second curve followed: it is drawn where the C2 prediction puts it, not where it was
    for (float t = .05f; t < .95f; t += .1f)
        EXPECT_TRUE(Around(image, Screen(b2.Point(t)), 2, IsCurve)) << "second curve not at t " << t;
    EXPECT_LT(StrayCurvePixels(image, {a2, b2}, 4), 3);
    int moved = 0;
    for (float t = .05f; t < .95f; t += .05f)
        if (DistanceToCurves(Screen(b.Point(t)), {a2, b2}) > 8) {
            moved++;
            EXPECT_FALSE(Around(image, Screen(b.Point(t)), 1, IsCurve)) << "second curve still at t " << t;
        }
    EXPECT_GT(moved, 2) << "the drag did not change the second curve enough to tell";
}

PROBE_TEST("bezier-curve", FrenetVariantShowsTheFrameArrows) {
    auto count = [](const Image &image, auto test) {
        int n = 0;
        for (int y = 0; y < image.height; y++)
            for (int x = 0; x < image.width; x++) n += test(Pixel(image, x, y));
        return n;
    };
    auto orange = [](Rgb p) { return p.r > 200 && p.g > 100 && p.g < 180 && p.b < 60; };
    auto green = [](Rgb p) { return p.g > 130 && p.r < 60 && p.b < 60; };
    auto purple = [](Rgb p) { return p.r > 120 && p.g < 50 && p.b > 160; };
    auto cyan = [](Rgb p) { return p.g > 150 && p.b > 150 && p.r < 60; };
    Image frenet = Render("bezier-curve", "frenet", kSize, kSize, 1.3);
    Image plain = Render("bezier-curve", "", kSize, kSize, 1.3);
    ASSERT_FALSE(frenet.Empty());
    for (auto [name, n, none] : {std::tuple{"tangent", count(frenet, orange), count(plain, orange)},
                                 std::tuple{"normal", count(frenet, green), count(plain, green)},
                                 std::tuple{"binormal", count(frenet, purple), count(plain, purple)},
                                 std::tuple{"curvature", count(frenet, cyan), count(plain, cyan)}}) {
        EXPECT_GT(n, 30) << name << " arrow missing";
        EXPECT_EQ(none, 0) << name << " colour in the plain variant";
    }
}

}  // namespace
}  // namespace abinitio::test
