// Probes of keyframes (secs 22.4, 22.6): the cow's origin and z-axis dots are at the key frame at a
// key time and at the CPU interpolation (slerp + linear, or Catmull-Rom in the spline variant)
// between keys.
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
    vec3 p0 = KeyFrame(0).position, p1 = KeyFrame(1).position, p2 = KeyFrame(2).position, p3 = KeyFrame(3).position;
    // Catmull-Rom at u = 1/2: (-p0 + 9 p1 + 9 p2 - p3) / 16.
    Frame f = Interpolate(KeyFrame(1), KeyFrame(2), .5f);
    vec3 linear = f.position;
    f.position = (9 * (p1 + p2) - p0 - p3) / 16;
    ASSERT_GT(length(Screen(f.position, kView) - Screen(linear, kView)), 3);
    ExpectFrame(image, f);
    Image atKey = Render("keyframes", "spline", kSize, kSize, 3);
    ExpectFrame(atKey, KeyFrame(3));  // the spline still passes through the keys
}

}  // namespace
}  // namespace abinitio::test
