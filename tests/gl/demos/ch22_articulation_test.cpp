// Probes of articulation's interaction (sec. 22.2): a drag on the upper arm turns it about the elbow
// with the Arcball, so the elbow stays and the wrist and the lamp head (the shade's tip) swing round
// it; a drag from the picked part's joint moves it with the Mover, its descendants following by the
// same translation; a click off the lamp changes nothing.
#include <string>

#include "../Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
const mat4 kPersp = Perspective(30, 1, .1f, 100);
// The demo's view and its lamp at the start pose (demos/ch22_articulation.cpp).
const mat4 kView = Translate(0, -.1f, -7.5f) * RotateX(15) * RotateY(-30);
const mat4 kLower = Translate(0, -1, 0) * Translate(0, .2f, 0) * RotateZ(30);
const mat4 kUpper = kLower * Translate(0, 1.2f, 0) * RotateZ(-70);
const mat4 kShade = kUpper * Translate(0, 1, 0) * RotateZ(-40);

vec2 Screen(const mat4 &frame, vec3 p) {
    return ScreenPoint(Vec3(frame * vec4(p, 1)), kPersp * kView, kSize, kSize);
}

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
    vec2 elbow = Screen(kUpper, vec3()), wrist = Screen(kShade, vec3()),
         tip = Screen(kShade, vec3(0, .45f, 0));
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
    vec2 elbow = Screen(kUpper, vec3()), wrist = Screen(kShade, vec3());
    vec2 onArm = lerp(elbow, wrist, .6f), shift(-40, 30);
    // a click picks the upper arm; a drag from its joint ring then moves it
    std::string script = Event(.05, "down", onArm) + Event(.1, "up", onArm) + Event(.15, "down", elbow);
    for (int i = 1; i <= 4; i++) script += Event(.15 + .05 * i, "move", elbow + shift * (i / 4.f));
    script += Event(.4, "up", elbow + shift);
    Image after = Render("articulation", "", kSize, kSize, 1, script);
    ASSERT_FALSE(after.Empty());
    // the 3-D translation that keeps the joint under the cursor (in the plane facing the viewer)
    vec3 joint = MatrixOrigin(kUpper), moved = joint;
    Mover mover;
    mover.Down(&moved, elbow.x, elbow.y, kView, kPersp, kSize, kSize);
    mover.Drag(elbow.x + shift.x, elbow.y + shift.y, kView, kPersp, kSize, kSize);
    mat4 by = Translate(moved - joint);
    Lamp a = Markers(after);
    EXPECT_LT(length(a.elbow.centre - (elbow + shift)), 1.5)
        << "the Mover did not keep the joint under the cursor";
    EXPECT_LT(length(a.wrist.centre - Screen(by * kShade, vec3())), 1.5) << "the child did not follow";
    EXPECT_LT(length(a.tip.centre - Screen(by * kShade, vec3(0, .45f, 0))), 1.5)
        << "the grandchild did not follow";
}

PROBE_TEST("articulation", ArticulationClickOffTheLampChangesNothing) {
    Image before = Render("articulation", "", kSize, kSize, 1);
    Image after = Render("articulation", "", kSize, kSize, 1, DragScript(vec2(380, 380), vec2(300, 390)));
    EXPECT_LT(MeanDifference(before, after), .01);
}

}  // namespace
}  // namespace abinitio::test
