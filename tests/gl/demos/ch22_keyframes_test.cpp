// Probes of keyframes (secs 22.4, 22.6): the cow's origin and z-axis dots are at the key frame at a
// key time and at the CPU interpolation (slerp + linear, or Catmull-Rom in the spline variant)
// between keys (the spline variant's position only: its orientation is a Catmull-Rom of the keys'
// quaternions through slerps, probed with the frame a quarter of the way between keys); at a key
// time the moving cow stays visible inside its ghost instead of vanishing into it.
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Quaternion.h"
#include "kit/KeyframesKeys.h"
#include "probes/Geometry.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;
// Where the demo's perspective and the view put a point.
vec2 Screen(vec3 p, const mat4 &view) { return ViewPixel(p, view, kSize); }

using namespace abinitio::kit::keyframes_keys;

// The image shows frame f: the cow's origin (red dot) and nose (green dot) where f puts them.
void ExpectFrame(const Image &image, const Frame &f) {
    ExpectBlobAt(FindBlob(image, IsRed), Screen(f.position, kView), "origin");
    ExpectBlobAt(FindBlob(image, IsGreen), Screen(Vec3(f.GetMatrix() * vec4(kNose, 1)), kView), "z axis");
}

PROBE_TEST("keyframes", KeyframesAtKeyAndBetween) {
    for (int i : {1, 2}) {
        Image image = Render("keyframes", "", kSize, kSize, i);
        ASSERT_FALSE(image.Empty());
        ExpectFrame(image, KeyFrame(i));
    }
    Image between = Render("keyframes", "", kSize, kSize, 1.5);
    ASSERT_FALSE(between.Empty());
    Frame mid = Interpolate(KeyFrame(1), KeyFrame(2), .5f);
    // Slerp, not a blend of matrices: the midpoint orientation is a unit rotation between the keys.
    EXPECT_NEAR(mid.orientation.Length(), 1, 1e-4);
    ExpectFrame(between, mid);
}

PROBE_TEST("keyframes", KeyframesSplinePosition) {
    Image image = Render("keyframes", "spline", kSize, kSize, 1.5);
    ASSERT_FALSE(image.Empty());
    vec3 p0 = KeyFrame(0).position, p1 = KeyFrame(1).position, p2 = KeyFrame(2).position,
         p3 = KeyFrame(3).position;
    // Catmull-Rom at u = 1/2: (-p0 + 9 p1 + 9 p2 - p3) / 16.
    Frame f = Interpolate(KeyFrame(1), KeyFrame(2), .5f);
    vec3 linear = f.position;
    f.position = (9 * (p1 + p2) - p0 - p3) / 16;
    ASSERT_GT(length(Screen(f.position, kView) - Screen(linear, kView)), 3);
    ExpectBlobAt(FindBlob(image, IsRed), Screen(f.position, kView), "origin");  // orientation: below
    Image atKey = Render("keyframes", "spline", kSize, kSize, 3);
    ExpectFrame(atKey, KeyFrame(3));  // the spline still passes through the keys
}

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
    Quaternion q0 = KeyFrame((i + 3) % 4).orientation, q1 = KeyFrame(i).orientation,
               q2 = KeyFrame((i + 1) % 4).orientation, q3 = KeyFrame((i + 2) % 4).orientation;
    Quaternion a1 = Slerp(q0, q1, u + 1), a2 = Slerp(q1, q2, u), a3 = Slerp(q2, q3, u - 1);
    return Slerp(Slerp(a1, a2, (u + 1) / 2), Slerp(a2, a3, u / 2), u);
}

PROBE_TEST("keyframes", KeyframesSplineInterpolatesOrientationToo) {
    // a quarter of the way from key 1 to key 2 (at the middle the two orientations nearly agree)
    Image image = Render("keyframes", "spline", kSize, kSize, 1.25);
    ASSERT_FALSE(image.Empty());
    vec3 p0 = KeyFrame(0).position, p1 = KeyFrame(1).position, p2 = KeyFrame(2).position,
         p3 = KeyFrame(3).position;
    vec3 position = (-9 * p0 + 111 * p1 + 29 * p2 - 3 * p3) / 128;  // Catmull-Rom at u = 1/4
    float scale = .75f * KeyFrame(1).scale + .25f * KeyFrame(2).scale;
    Frame spline(position, scale, SplineOrientation(1, .25f)),
        slerped(position, scale, Slerp(KeyFrame(1).orientation, KeyFrame(2).orientation, .25f));
    vec2 want = Screen(Vec3(spline.GetMatrix() * vec4(kNose, 1)), kView);
    vec2 slerpNose = Screen(Vec3(slerped.GetMatrix() * vec4(kNose, 1)), kView);
    ASSERT_GT(length(want - slerpNose), 4) << "the probe cannot tell the two orientations apart";
    Blob nose = FindBlob(image, IsGreen);
    ASSERT_GT(nose.count, 40);
    EXPECT_LT(length(nose.centre - want), 1.5) << "the orientation is not the quaternion spline's";
    // and the spline still passes through the keys' orientations
    Image atKey = Render("keyframes", "spline", kSize, kSize, 2);
    nose = FindBlob(atKey, IsGreen);
    EXPECT_LT(length(nose.centre - Screen(Vec3(KeyFrame(2).GetMatrix() * vec4(kNose, 1)), kView)), 1.5);
}

}  // namespace
}  // namespace abinitio::test
