// Probes of chapter 22 (animation): in articulation the joint dots sit where the CPU hierarchy
// (parent.toWorld * child.wrtParent, recomputed here) puts them, and turning the shoulder moves the
// elbow, wrist and tip as predicted while turning the elbow leaves the elbow dot alone; in keyframes
// the cow's origin and z-axis dots are at the key frame at a key time and at the CPU interpolation
// (slerp + linear, or Catmull-Rom in the spline variant) between keys; in animate the ball is
// squashed (wider than tall) at contact with its bottom on the floor, round at the top, stretched in
// flight, and never deformed in the rigid variant.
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
    int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;  // bounding box (inclusive)
};
template <typename F>
Blob Find(const Image &image, F test) {
    Blob b;
    double sx = 0, sy = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++)
            if (test(Pixel(image, x, y))) {
                b.count++, sx += x, sy += y;
                b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y),
                b.y1 = std::max(b.y1, y);
            }
    if (b.count) b.centre = vec2(float(sx / b.count), float(sy / b.count));
    return b;
}
vec2 Screen(vec3 p, const mat4 &view) { return ScreenPoint(p, kPersp * view, kSize, kSize); }
void ExpectAt(const Blob &b, vec2 want, const char *what) {
    EXPECT_GT(b.count, 40) << what << " dot missing";
    EXPECT_NEAR(b.centre.x, want.x, 1.5) << what;
    EXPECT_NEAR(b.centre.y, want.y, 1.5) << what;
}

// ---------------------------------------------------------------- articulation
// The demo's lamp (demos/ch22_articulation.cpp): joints and view.
const mat4 kLampView = Translate(0, -.1f, -7.5f) * RotateX(15) * RotateY(-30);
struct LampPoints {
    vec2 elbow, wrist, tip;
};
LampPoints Lamp(vec3 a) {
    mat4 base = Translate(0, -1, 0);
    mat4 lower = base * Translate(0, .2f, 0) * RotateZ(a.x);
    mat4 upper = lower * Translate(0, 1.2f, 0) * RotateZ(a.y);
    mat4 shade = upper * Translate(0, 1, 0) * RotateZ(a.z);
    return {Screen(MatrixOrigin(upper), kLampView), Screen(MatrixOrigin(shade), kLampView),
            Screen(Vec3(shade * vec4(0, .45f, 0, 1)), kLampView)};
}
void ExpectLamp(const Image &image, const LampPoints &want) {
    ExpectAt(Find(image, IsGreen), want.elbow, "elbow");
    ExpectAt(Find(image, IsBlue), want.wrist, "wrist");
    ExpectAt(Find(image, IsRed), want.tip, "tip");
}

PROBE_TEST("articulation", ArticulationParentCarriesChildren) {
    Image start = Render("articulation", "", kSize, kSize, 1);
    ASSERT_FALSE(start.Empty());
    ExpectLamp(start, Lamp(vec3(30, -70, -40)));
    // Three presses of Q turn the shoulder 30 degrees: everything beyond it moves.
    Image turned = Render("articulation", "", kSize, kSize, 1, "0.1 key Q; 0.2 key Q; 0.3 key Q");
    ASSERT_FALSE(turned.Empty());
    LampPoints want = Lamp(vec3(60, -70, -40));
    ASSERT_GT(length(want.elbow - Lamp(vec3(30, -70, -40)).elbow), 20);
    ExpectLamp(turned, want);
}

PROBE_TEST("articulation", ArticulationChildDoesNotMoveParent) {
    // The elbow turns the upper arm and shade; the elbow joint itself (the upper arm's origin) stays.
    Image image = Render("articulation", "", kSize, kSize, 1, "0.1 key S; 0.2 key S; 0.3 key S");
    ASSERT_FALSE(image.Empty());
    LampPoints want = Lamp(vec3(30, -100, -40));
    ASSERT_GT(length(want.tip - Lamp(vec3(30, -70, -40)).tip), 20);
    ExpectLamp(image, want);
}

// ---------------------------------------------------------------- keyframes
const mat4 kKeyView = Translate(0, 0, -7) * RotateX(15);
Frame Key(int i) {
    const vec3 positions[4] = {{-1.3f, -.6f, 0}, {-.4f, .8f, -.5f}, {1.3f, .4f, 0}, {.5f, -.8f, .6f}};
    const float scales[4] = {.45f, .6f, .4f, .55f};
    const vec3 axes[4] = {{0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}};
    const float degrees[4] = {-30, 120, 200, 60};
    return Frame(positions[i], scales[i], Quaternion(axes[i], Radians(degrees[i])));
}
void ExpectFrame(const Image &image, const Frame &f) {
    ExpectAt(Find(image, IsRed), Screen(f.position, kKeyView), "origin");
    ExpectAt(Find(image, IsGreen), Screen(Vec3(f.GetMatrix() * vec4(0, 0, 1.3f, 1)), kKeyView), "z axis");
}

PROBE_TEST("keyframes", KeyframesAtKeyAndBetween) {
    for (int i : {1, 2}) {
        Image image = Render("keyframes", "", kSize, kSize, i);
        ASSERT_FALSE(image.Empty());
        ExpectFrame(image, Key(i));
    }
    Image between = Render("keyframes", "", kSize, kSize, 1.5);
    ASSERT_FALSE(between.Empty());
    Frame mid = Interpolate(Key(1), Key(2), .5f);
    // Slerp, not a blend of matrices: the midpoint orientation is a unit rotation between the keys.
    EXPECT_NEAR(mid.orientation.Length(), 1, 1e-4);
    ExpectFrame(between, mid);
}

PROBE_TEST("keyframes", KeyframesSplinePosition) {
    Image image = Render("keyframes", "spline", kSize, kSize, 1.5);
    ASSERT_FALSE(image.Empty());
    vec3 p0 = Key(0).position, p1 = Key(1).position, p2 = Key(2).position, p3 = Key(3).position;
    // Catmull-Rom at u = 1/2: (-p0 + 9 p1 + 9 p2 - p3) / 16.
    Frame f = Interpolate(Key(1), Key(2), .5f);
    vec3 linear = f.position;
    f.position = (9 * (p1 + p2) - p0 - p3) / 16;
    ASSERT_GT(length(Screen(f.position, kKeyView) - Screen(linear, kKeyView)), 3);
    ExpectAt(Find(image, IsRed), Screen(f.position, kKeyView), "origin");  // orientation: ch22_keyframes_test
    Image atKey = Render("keyframes", "spline", kSize, kSize, 3);
    ExpectFrame(atKey, Key(3));  // the spline still passes through the keys
}

// ---------------------------------------------------------------- animate
bool IsBall(Rgb p) { return p.r > p.g + 60 && p.r > p.b + 60; }
double Ratio(const Blob &b) { return double(b.x1 - b.x0 + 1) / (b.y1 - b.y0 + 1); }

PROBE_TEST("animate", AnimateSquashAtContactStretchInFlight) {
    Image contact = Render("animate", "", kSize, kSize, 0), top = Render("animate", "", kSize, kSize, .5),
          flight = Render("animate", "", kSize, kSize, .25);
    ASSERT_FALSE(contact.Empty());
    Blob c = Find(contact, IsBall), t = Find(top, IsBall), f = Find(flight, IsBall);
    ASSERT_GT(c.count, 500);
    ASSERT_GT(t.count, 500);
    EXPECT_GT(Ratio(c), 1.6) << "no squash at contact";
    EXPECT_NEAR(Ratio(t), 1, .06) << "round at the top, where it is slowest";
    EXPECT_LT(Ratio(f), .92) << "no stretch in flight";
    EXPECT_GT(t.centre.y, c.centre.y + 100) << "the ball did not rise";
    // Squashed, its bottom still rests on the floor (world y = -1 below its centre, x = 0 at time 0).
    vec2 floor = Screen(vec3(0, -1, 0), Translate(0, -.2f, -6.5f));
    EXPECT_NEAR(c.y0, floor.y, 2.5);
}

PROBE_TEST("animate", AnimateRigidVariantKeepsItsShape) {
    Image contact = Render("animate", "rigid", kSize, kSize, 0);
    ASSERT_FALSE(contact.Empty());
    Blob c = Find(contact, IsBall);
    ASSERT_GT(c.count, 500);
    EXPECT_NEAR(Ratio(c), 1, .06);
}

}  // namespace
}  // namespace abinitio::test
