// Probes of animate (secs 22.1, 22.5): the ball is squashed (wider than tall) at contact with its
// bottom on the floor, round at the top, stretched in flight, and never deformed in the rigid variant.
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/AnimateScene.h"
#include "probes/Geometry.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;
// Where the demo's perspective and the view put a point.
vec2 Screen(vec3 p, const mat4 &view) { return ViewPixel(p, view, kSize); }

bool IsBall(Rgb p) { return p.r > p.g + 60 && p.r > p.b + 60; }
double Ratio(const Blob &b) { return double(b.x1 - b.x0 + 1) / (b.y1 - b.y0 + 1); }

PROBE_TEST("animate", AnimateSquashAtContactStretchInFlight) {
    Image contact = Render("animate", "", kSize, kSize, 0), top = Render("animate", "", kSize, kSize, .5),
          flight = Render("animate", "", kSize, kSize, .25);
    ASSERT_FALSE(contact.Empty());
    Blob c = FindBlob(contact, IsBall), t = FindBlob(top, IsBall), f = FindBlob(flight, IsBall);
    ASSERT_GT(c.count, 500);
    ASSERT_GT(t.count, 500);
    EXPECT_GT(Ratio(c), 1.6) << "no squash at contact";
    EXPECT_NEAR(Ratio(t), 1, .06) << "round at the top, where it is slowest";
    EXPECT_LT(Ratio(f), .92) << "no stretch in flight";
    EXPECT_GT(t.centre.y, c.centre.y + 100) << "the ball did not rise";
    // Squashed, its bottom still rests on the floor (world y = kFloor below its centre, x = 0 at time 0).
    vec2 floor = Screen(vec3(0, kit::animate_scene::kFloor, 0), kit::animate_scene::kView);
    EXPECT_NEAR(c.y0, floor.y, 2.5);
}

PROBE_TEST("animate", AnimateRigidVariantKeepsItsShape) {
    Image contact = Render("animate", "rigid", kSize, kSize, 0);
    ASSERT_FALSE(contact.Empty());
    Blob c = FindBlob(contact, IsBall);
    ASSERT_GT(c.count, 500);
    EXPECT_NEAR(Ratio(c), 1, .06);
}

}  // namespace
}  // namespace abinitio::test
