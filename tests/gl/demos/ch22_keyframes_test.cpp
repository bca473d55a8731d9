// Probes of keyframes (sec. 22.6): at a key time the moving cow stays visible inside its ghost
// instead of vanishing into it; the spline variant's higher-order interpolant turns the orientation
// too (Catmull-Rom of the keys' quaternions through slerps), not only the position, and still
// passes through the keys.
#include <cmath>

#include "../Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Quaternion.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
const mat4 kPersp = Perspective(30, 1, .1f, 100);
const mat4 kView = Translate(0, 0, -7) * RotateX(15);  // the demo's (demos/ch22_keyframes.cpp)
const vec3 kNose(0, 0, 1.3f);

// The demo's keys.
Frame Key(int i) {
    const vec3 positions[4] = {{-1.3f, -.6f, 0}, {-.4f, .8f, -.5f}, {1.3f, .4f, 0}, {.5f, -.8f, .6f}};
    const float scales[4] = {.45f, .6f, .4f, .55f};
    const vec3 axes[4] = {{0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}};
    const float degrees[4] = {-30, 120, 200, 60};
    return Frame(positions[i], scales[i], Quaternion(axes[i], Radians(degrees[i])));
}
vec2 Screen(vec3 p) { return ScreenPoint(p, kPersp * kView, kSize, kSize); }

// Pixels of the moving cow's warm colour (the ghosts are grey, the background blue-grey).
int WarmPixels(const Image &image) {
    int n = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            n += p.r > p.b + 30 && p.g > p.b + 15 && p.r < 250;
        }
    return n;
}
// The centroid of the pure green marker (the point on the cow's z axis).
vec2 GreenDot(const Image &image, int *count) {
    vec2 sum;
    *count = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            if (p.g > 200 && p.r < 60 && p.b < 60) ++*count, sum += vec2(float(x), float(y));
        }
    return *count ? sum / float(*count) : sum;
}

PROBE_TEST("keyframes", KeyframesMovingCowStaysVisibleInsideItsGhost) {
    // at the key the cow coincides with its ghost; a moment later it has left it
    Image atKey = Render("keyframes", "", kSize, kSize, 1),
          after = Render("keyframes", "", kSize, kSize, 1.03);
    ASSERT_FALSE(atKey.Empty());
    int at = WarmPixels(atKey), off = WarmPixels(after);
    ASSERT_GT(off, 2000) << "the moving cow is not drawn in its warm colour";
    EXPECT_GT(at, .8 * off) << "the moving cow vanished into its ghost at the key";
}

// Catmull-Rom of unit quaternions by slerps (the Barry-Goldman pyramid, keys at -1, 0, 1, 2).
Quaternion SplineOrientation(int i, float u) {
    Quaternion q0 = Key((i + 3) % 4).orientation, q1 = Key(i).orientation, q2 = Key((i + 1) % 4).orientation,
               q3 = Key((i + 2) % 4).orientation;
    Quaternion a1 = Slerp(q0, q1, u + 1), a2 = Slerp(q1, q2, u), a3 = Slerp(q2, q3, u - 1);
    return Slerp(Slerp(a1, a2, (u + 1) / 2), Slerp(a2, a3, u / 2), u);
}

PROBE_TEST("keyframes", KeyframesSplineInterpolatesOrientationToo) {
    // a quarter of the way from key 1 to key 2 (at the middle the two orientations nearly agree)
    Image image = Render("keyframes", "spline", kSize, kSize, 1.25);
    ASSERT_FALSE(image.Empty());
    vec3 p0 = Key(0).position, p1 = Key(1).position, p2 = Key(2).position, p3 = Key(3).position;
    vec3 position = (-9 * p0 + 111 * p1 + 29 * p2 - 3 * p3) / 128;  // Catmull-Rom at u = 1/4
    float scale = .75f * Key(1).scale + .25f * Key(2).scale;
    Frame spline(position, scale, SplineOrientation(1, .25f)),
        slerped(position, scale, Slerp(Key(1).orientation, Key(2).orientation, .25f));
    vec2 want = Screen(Vec3(spline.GetMatrix() * vec4(kNose, 1)));
    vec2 slerpNose = Screen(Vec3(slerped.GetMatrix() * vec4(kNose, 1)));
    ASSERT_GT(length(want - slerpNose), 4) << "the probe cannot tell the two orientations apart";
    int count = 0;
    vec2 nose = GreenDot(image, &count);
    ASSERT_GT(count, 40);
    EXPECT_LT(length(nose - want), 1.5) << "the orientation is not the quaternion spline's";
    // and the spline still passes through the keys' orientations
    Image atKey = Render("keyframes", "spline", kSize, kSize, 2);
    nose = GreenDot(atKey, &count);
    EXPECT_LT(length(nose - Screen(Vec3(Key(2).GetMatrix() * vec4(kNose, 1)))), 1.5);
}

}  // namespace
}  // namespace abinitio::test
