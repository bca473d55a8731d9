// Probes of euler-vs-quaternion (sec 21.4, figure 21-10): at its midpoint the slerped pointer is
// where the CPU Slerp puts it (a quarter turn about y halved) and the Euler one elsewhere; at the
// start and end they agree.
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Quaternion.h"
#include "probes/Geometry.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;
// Where the demo's perspective and the view put a point.
vec2 Screen(vec3 p, const mat4 &view) { return ViewPixel(p, view, kSize); }

const mat4 kEqView = Translate(-.2f, .15f, -7.2f) * RotateX(25) * RotateY(-20);
const vec3 kEulerCentre(-.95f, 0, 0), kQuatCentre(.95f, 0, 0), kTip(.75f, 0, 0);
mat4 Euler(vec3 e) { return RotateZ(e.z) * RotateY(e.y) * RotateX(e.x); }
vec2 TipAt(const mat4 &r, vec3 centre) { return Screen(centre + Vec3(r * vec4(kTip, 1)), kEqView); }

PROBE_TEST("euler-vs-quaternion", EulerVsQuaternionMidpointIsSlerp) {
    Quaternion qa, qb(Euler(vec3(90, 90, 90)));
    // The end key is a quarter turn about y, so the slerp's midpoint is an eighth turn about y.
    EXPECT_NEAR(std::fabs(Dot(qb, Quaternion(RotateY(90)))), 1, 1e-4);
    mat4 slerp = Slerp(qa, qb, .5f).GetMatrix();
    vec2 wantQ = TipAt(slerp, kQuatCentre), wantE = TipAt(Euler(vec3(45, 45, 45)), kEulerCentre);
    EXPECT_LT(length(wantQ - TipAt(RotateY(45), kQuatCentre)), .5);
    Image image = Render("euler-vs-quaternion", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    Blob q = FindBlob(image, IsGreen), e = FindBlob(image, IsRed);
    EXPECT_GT(q.count, 40);
    EXPECT_GT(e.count, 40);
    EXPECT_NEAR(q.centre.x, wantQ.x, 1.5);
    EXPECT_NEAR(q.centre.y, wantQ.y, 1.5);
    EXPECT_NEAR(e.centre.x, wantE.x, 1.5);
    EXPECT_NEAR(e.centre.y, wantE.y, 1.5);
    // Where the slerp would put the Euler pointer's tip: the Euler one is far from it.
    vec2 slerpOnLeft = TipAt(slerp, kEulerCentre);
    EXPECT_GT(length(e.centre - slerpOnLeft), 15) << "the Euler interpolation should differ from the slerp";
}

PROBE_TEST("euler-vs-quaternion", EulerVsQuaternionStartAndEndAgree) {
    for (double time : {0.0, 2.0}) {
        mat4 r = time == 0 ? mat4() : RotateY(90);
        Image image = Render("euler-vs-quaternion", "", kSize, kSize, time);
        ASSERT_FALSE(image.Empty());
        Blob q = FindBlob(image, IsGreen), e = FindBlob(image, IsRed);
        EXPECT_LT(length(q.centre - TipAt(r, kQuatCentre)), 2) << "time " << time;
        EXPECT_LT(length(e.centre - TipAt(r, kEulerCentre)), 2) << "time " << time;
    }
}

}  // namespace
}  // namespace abinitio::test
