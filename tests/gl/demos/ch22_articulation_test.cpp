// Probes of articulation (sec 22.2): the joint dots sit where the CPU hierarchy (parent.toWorld *
// child.wrtParent, recomputed here) puts them, and turning the shoulder moves the elbow, wrist and tip
// as predicted while turning the elbow leaves the elbow dot alone. Picking (namespace picking): a drag on the
// upper arm turns it about the elbow with the Arcball, so the elbow stays and the wrist and the shade's tip
// swing round it; a drag from the picked part's joint moves it with the Mover, its descendants following by
// the same translation; a click off the lamp changes nothing.
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"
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

// The book's interaction: parts picked by the mouse.
namespace picking {

const mat4 kPersp = kit::ViewPerspective(1);  // the demo's, for the Mover
// The lamp's parts at the start pose, from the demo's lengths and angles (kit/ArticulationLamp.h).
const mat4 kLowerArm = kBasePlace * Translate(0, kBaseHeight, 0) * RotateZ(kStartAngles.x);
const mat4 kUpperArm = kLowerArm * Translate(0, kLower, 0) * RotateZ(kStartAngles.y);
const mat4 kShadePart = kUpperArm * Translate(0, kUpper, 0) * RotateZ(kStartAngles.z);

// Where p of the part placed by frame shows.
vec2 OnPart(const mat4 &frame, vec3 p) { return Screen(Vec3(frame * vec4(p, 1)), kView); }

// The centroid of the pixels of one pure marker colour (0 red, 1 green, 2 blue); count 0 if none.
struct Dot {
    int count = 0;
    vec2 centre;
};
Dot Find(const Image &image, int channel) {
    Dot d;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            int c[3] = {p.r, p.g, p.b};
            if (c[channel] > 200 && c[(channel + 1) % 3] < 60 && c[(channel + 2) % 3] < 60)
                d.count++, d.centre += vec2(float(x), float(y));
        }
    if (d.count) d.centre = d.centre / float(d.count);
    return d;
}
struct Lamp {
    Dot tip, elbow, wrist;
};
Lamp Markers(const Image &image) { return {Find(image, 0), Find(image, 1), Find(image, 2)}; }
std::string Event(double time, const char *what, vec2 p) {
    return std::to_string(time) + " " + what + " " + std::to_string(p.x) + " " + std::to_string(p.y) + "; ";
}

PROBE_TEST("articulation", ArticulationDragOnUpperArmTurnsItAboutTheElbow) {
    vec2 elbow = OnPart(kUpperArm, vec3()), wrist = OnPart(kShadePart, vec3()),
         tip = OnPart(kShadePart, vec3(0, kShade, 0));
    vec2 onArm = lerp(elbow, wrist, .6f), across = normalize(vec2(wrist.y - elbow.y, elbow.x - wrist.x));
    Image before = Render("articulation", "", kSize, kSize, 1);
    Image after = Render("articulation", "", kSize, kSize, 1, DragScript(onArm, onArm + 50.f * across));
    ASSERT_FALSE(after.Empty());
    Lamp a = Markers(after);
    ASSERT_GT(a.elbow.count, 40);
    ASSERT_GT(a.tip.count, 40);
    EXPECT_LT(length(Markers(before).tip.centre - tip), 1.5) << "the start pose is not the demo's";
    // the joint the arm turns about stays; the parts beyond it swing round it
    EXPECT_LT(length(a.elbow.centre - elbow), 1.5) << "the elbow moved: the arm did not turn about it";
    EXPECT_GT(length(a.wrist.centre - wrist), 20) << "the wrist did not follow the upper arm";
    EXPECT_GT(length(a.tip.centre - tip), 20) << "the lamp head did not follow the upper arm";
}

PROBE_TEST("articulation", ArticulationDragFromTheJointMovesThePartAndItsChildren) {
    vec2 elbow = OnPart(kUpperArm, vec3()), wrist = OnPart(kShadePart, vec3());
    vec2 onArm = lerp(elbow, wrist, .6f), shift(-40, 30);
    // a click picks the upper arm; a drag from its joint ring then moves it
    std::string script = Event(.05, "down", onArm) + Event(.1, "up", onArm) + Event(.15, "down", elbow);
    for (int i = 1; i <= 4; i++) script += Event(.15 + .05 * i, "move", elbow + shift * (i / 4.f));
    script += Event(.4, "up", elbow + shift);
    Image after = Render("articulation", "", kSize, kSize, 1, script);
    ASSERT_FALSE(after.Empty());
    // the 3-D translation that keeps the joint under the cursor (in the plane facing the viewer)
    vec3 joint = MatrixOrigin(kUpperArm), moved = joint;
    Mover mover;
    mover.Down(&moved, elbow.x, elbow.y, kView, kPersp, kSize, kSize);
    mover.Drag(elbow.x + shift.x, elbow.y + shift.y, kView, kPersp, kSize, kSize);
    mat4 by = Translate(moved - joint);
    Lamp a = Markers(after);
    EXPECT_LT(length(a.elbow.centre - (elbow + shift)), 1.5)
        << "the Mover did not keep the joint under the cursor";
    EXPECT_LT(length(a.wrist.centre - OnPart(by * kShadePart, vec3())), 1.5) << "the child did not follow";
    EXPECT_LT(length(a.tip.centre - OnPart(by * kShadePart, vec3(0, kShade, 0))), 1.5)
        << "the grandchild did not follow";
}

PROBE_TEST("articulation", ArticulationClickOffTheLampChangesNothing) {
    Image before = Render("articulation", "", kSize, kSize, 1);
    Image after = Render("articulation", "", kSize, kSize, 1, DragScript(vec2(380, 380), vec2(300, 390)));
    EXPECT_LT(MeanDifference(before, after), .01);
}

}  // namespace picking

}  // namespace
}  // namespace abinitio::test
