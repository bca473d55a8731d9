// Probes of arcball-meshes (sec 21.8): a rotating drag on one mesh changes only that mesh, draws the
// drag's arc on that mesh's ball while the button is down (as the arcball demo does), and a drag on a
// centre dot moves only that mesh's origin.
#include <algorithm>
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/ArcballMeshesScene.h"
#include "probes/Geometry.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;
// Where the demo's perspective and the view put a point.
vec2 Screen(vec3 p, const mat4 &view) { return ViewPixel(p, view, kSize); }

// Mean channel difference over a rectangle, or over the disk of radius r about c when r > 0.
double RegionDifference(const Image &a, const Image &b, int x0, int x1, int y0, int y1, vec2 c = {},
                        float r = 0) {
    double sum = 0;
    int n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            if (r > 0 && length(vec2(float(x), float(y)) - c) > r) continue;
            sum += Distance(Pixel(a, x, y), Pixel(b, x, y)) / 3.0, n++;
        }
    return n ? sum / n : 0;
}

using namespace abinitio::kit::arcball_meshes_scene;

vec2 OriginPx(int i) { return Screen(kStarts[i], kView); }

PROBE_TEST("arcball-meshes", ArcballMeshesRotateDragTurnsOnlyThatMesh) {
    vec2 c = OriginPx(1);
    Image before = Render("arcball-meshes", "", kSize, kSize, 1);
    Image after = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(c + vec2(30, 0), c + vec2(0, 40)));
    ASSERT_FALSE(after.Empty());
    vec2 l = OriginPx(0), r = OriginPx(2);
    // Inside the box's ball (its circle is about 69 pixels out) the box turned; the others did not.
    EXPECT_GT(RegionDifference(before, after, int(c.x) - 60, int(c.x) + 60, 140, 260, c, 55), 5)
        << "the box did not turn";
    EXPECT_LT(RegionDifference(before, after, int(l.x) - 60, int(l.x) + 60, 130, 270), .01)
        << "the cow changed";
    EXPECT_LT(RegionDifference(before, after, int(r.x) - 60, int(r.x) + 60, 130, 270), .01)
        << "the ball changed";
    Blob dot = FindBlob(after, IsGreen);
    EXPECT_NEAR(dot.centre.x, c.x, 1) << "a rotation keeps the box's centre";
    EXPECT_NEAR(dot.centre.y, c.y, 1);
}

// The mesh's arcball radius in pixels: its world ball projected at its origin's depth.
float MeshBallRadius(int i) {
    return length(Screen(kStarts[i] + vec3(kBallWorld, 0, 0), kView) - OriginPx(i));
}
// The demo's sphere vector under the mouse for the ball of radius r about c (inside the circle).
vec3 SphereV(vec2 mouse, vec2 c, float r) {
    vec2 d = (mouse - c) / r;
    return vec3(d, std::sqrt(std::max(0.f, 1 - dot(d, d))));
}

PROBE_TEST("arcball-meshes", ArcballMeshesArcIsDrawnDuringDrag) {
    vec2 c = OriginPx(1), from = c + vec2(30, 0), to = c + vec2(0, 40);
    float r = MeshBallRadius(1);
    Image dragging = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(from, to, "", false));
    Image released = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(dragging.Empty());
    vec3 v1 = SphereV(from, c, r), v2 = SphereV(to, c, r);
    auto yellow = [](Rgb p) { return Near(p, 255, 204, 0, 40); };
    // Points along the great-circle arc between the two sphere vectors, seen from the front, from its
    // down end (a dot; the mouse end is a ring, hollow at its centre).
    for (float s : {0.f, .25f, .5f, .75f}) {
        vec3 v = normalize((1 - s) * v1 + s * v2);
        vec2 p = c + r * vec2(v.x, v.y);
        int x = int(std::lround(p.x)), y = int(std::lround(p.y));
        EXPECT_TRUE(yellow(Pixel(dragging, x, y))) << "no arc at s = " << s << " (" << x << ", " << y << ")";
        EXPECT_FALSE(yellow(Pixel(released, x, y))) << "the arc stays after the button is up, s = " << s;
    }
    // The arc lies on the box's ball: nothing yellow outside its circle.
    Blob arc = FindBlob(dragging, yellow);
    EXPECT_GT(arc.count, 100) << "the arc is missing";
    EXPECT_EQ(FindBlob(dragging, yellow, 0, int(c.x - r) - 8).count, 0) << "yellow left of the box's ball";
    EXPECT_EQ(FindBlob(dragging, yellow, int(c.x + r) + 8).count, 0) << "yellow right of the box's ball";
}

PROBE_TEST("arcball-meshes", ArcballMeshesDotDragMovesOnlyThatMesh) {
    vec2 from = OriginPx(2), to = vec2(300, 320);
    Image before = Render("arcball-meshes", "", kSize, kSize, 1);
    Image after = Render("arcball-meshes", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(after.Empty());
    Blob blue = FindBlob(after, IsBlue), red = FindBlob(after, IsRed), green = FindBlob(after, IsGreen);
    EXPECT_GT(blue.count, 40);
    EXPECT_NEAR(blue.centre.x, to.x, 1.5) << "the ball did not follow the Mover";
    EXPECT_NEAR(blue.centre.y, to.y, 1.5);
    EXPECT_NEAR(red.centre.x, OriginPx(0).x, 1);
    EXPECT_NEAR(green.centre.x, OriginPx(1).x, 1);
    vec2 l = OriginPx(0);
    EXPECT_LT(RegionDifference(before, after, int(l.x) - 60, int(l.x) + 60, 130, 270), .01)
        << "the cow changed";
    // The ball left its old place: the background shows there now.
    EXPECT_TRUE(Near(Pixel(after, int(from.x), int(from.y) - 20), 46, 51, 61, 6));
}

}  // namespace
}  // namespace abinitio::test
