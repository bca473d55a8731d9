// Probes of articulation (sec 22.2): the joint dots sit where the CPU hierarchy (parent.toWorld *
// child.wrtParent, recomputed here) puts them, and turning the shoulder moves the elbow, wrist and tip
// as predicted while turning the elbow leaves the elbow dot alone.
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/ArticulationLamp.h"
#include "probes/Geometry.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;
// Where the demo's perspective and the view put a point.
vec2 Screen(vec3 p, const mat4 &view) { return ViewPixel(p, view, kSize); }

using namespace abinitio::kit::lamp;

struct LampPoints {
    vec2 elbow, wrist, tip;
};
// Where the elbow, wrist and shade's tip dots are for joint angles a, composed here on the CPU from
// the lamp's lengths (parent.toWorld * child.wrtParent).
LampPoints Lamp(vec3 a) {
    mat4 lower = kBasePlace * Translate(0, kBaseHeight, 0) * RotateZ(a.x);
    mat4 upper = lower * Translate(0, kLower, 0) * RotateZ(a.y);
    mat4 shade = upper * Translate(0, kUpper, 0) * RotateZ(a.z);
    return {Screen(MatrixOrigin(upper), kView), Screen(MatrixOrigin(shade), kView),
            Screen(Vec3(shade * vec4(0, kShade, 0, 1)), kView)};
}
void ExpectLamp(const Image &image, const LampPoints &want) {
    ExpectBlobAt(FindBlob(image, IsGreen), want.elbow, "elbow");
    ExpectBlobAt(FindBlob(image, IsBlue), want.wrist, "wrist");
    ExpectBlobAt(FindBlob(image, IsRed), want.tip, "tip");
}

PROBE_TEST("articulation", ArticulationParentCarriesChildren) {
    Image start = Render("articulation", "", kSize, kSize, 1);
    ASSERT_FALSE(start.Empty());
    ExpectLamp(start, Lamp(kStartAngles));
    // Three presses of Q turn the shoulder 30 degrees: everything beyond it moves.
    Image turned = Render("articulation", "", kSize, kSize, 1, "0.1 key Q; 0.2 key Q; 0.3 key Q");
    ASSERT_FALSE(turned.Empty());
    LampPoints want = Lamp(kStartAngles + vec3(30, 0, 0));
    ASSERT_GT(length(want.elbow - Lamp(kStartAngles).elbow), 20);
    ExpectLamp(turned, want);
}

PROBE_TEST("articulation", ArticulationChildDoesNotMoveParent) {
    // The elbow turns the upper arm and shade; the elbow joint itself (the upper arm's origin) stays.
    Image image = Render("articulation", "", kSize, kSize, 1, "0.1 key S; 0.2 key S; 0.3 key S");
    ASSERT_FALSE(image.Empty());
    LampPoints want = Lamp(kStartAngles + vec3(0, -30, 0));
    ASSERT_GT(length(want.tip - Lamp(kStartAngles).tip), 20);
    ExpectLamp(image, want);
}

}  // namespace
}  // namespace abinitio::test
