// Probes of bezier-patch's book figures: in the subdivide variant (sec. 18.5, fig. 18-7) the 49
// control points are what the mouse drags, so dragging a point inside one sub-patch's 4 x 4 moves
// that sub-patch and leaves the other three exactly as they were; and the two evaluations of sec.
// 18.6 show in the picture: a dark dot at each de Casteljau point inside a yellow ring at the
// coefficient-matrix point.
#include <cmath>

#include "../Harness.h"
#include "../PatchProbes.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"

namespace abinitio::test {
namespace {

using namespace patches;

const Camera kCamera(kSize, kSize, vec3(-55, 0, 0), vec3(0, -.3f, -4.5f), 30);  // the demo's
vec2 Screen(vec3 p) { return ScreenPoint(p, kCamera.fullview, kSize, kSize); }

// Which sub-patch colour (orange, green, blue, purple: sub-patch a + 2b) p shows, or -1.
int SubPatchOf(Rgb p) {
    const vec3 colors[4] = {{1, .55f, .1f}, {.2f, .75f, .25f}, {.25f, .45f, .95f}, {.65f, .3f, .85f}};
    auto chroma = [](vec3 c) { return c / (c.x + c.y + c.z); };
    vec3 got = chroma(vec3(float(p.r), float(p.g), float(p.b)) + vec3(1, 1, 1));
    for (int k = 0; k < 4; k++)
        if (length(got - chroma(colors[k])) < .08f) return k;
    return -1;
}

PROBE_TEST("bezier-patch", BezierPatchSubdivideDragMovesOneSubPatchAlone) {
    vec3 q[7][7];
    DefaultPatch().Subdivide49(q);
    vec2 from = Screen(q[5][5]), to = from + vec2(0, 45);  // inside sub-patch 1 + 2 * 1 (purple)
    Image before = Render("bezier-patch", "subdivide", kSize, kSize, 1);
    Image after = Render("bezier-patch", "subdivide", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(after.Empty());
    int changed[4] = {0, 0, 0, 0}, shown[4] = {0, 0, 0, 0};
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            int k = SubPatchOf(Pixel(before, x, y));
            if (k < 0) continue;
            shown[k]++;
            changed[k] += Distance(Pixel(before, x, y), Pixel(after, x, y)) > 24;
        }
    EXPECT_GT(changed[3], 300) << "the dragged sub-patch did not move";
    for (int k = 0; k < 3; k++) {
        ASSERT_GT(shown[k], 1000) << "sub-patch " << k << " not shown";
        EXPECT_LT(changed[k], 20) << "sub-patch " << k << " moved with the other one";
    }
}

PROBE_TEST("bezier-patch", BezierPatchShowsBothEvaluationsAgreeing) {
    Image image = Render("bezier-patch", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    BezierPatch b = DefaultPatch();
    int shown = 0, samples = 0;  // the corners are control points, drawn over both marks
    for (int i = 0; i <= 4; i++)
        for (int j = 0; j <= 4; j++) {
            if ((i == 0 || i == 4) && (j == 0 || j == 4)) continue;
            float s = i / 4.f, t = j / 4.f;
            vec2 dot = Screen(b.Point(s, t)), ring = Screen(b.PointFromCoefficients(s, t));
            Rgb centre = Pixel(image, int(dot.x + .5f), int(dot.y + .5f));
            int yellow = 0;  // the ring, 11 pixels across, round the coefficient point
            for (int a = 0; a < 8; a++) {
                vec2 p = ring + 4.5f * vec2(std::cos(a * float(M_PI) / 4), std::sin(a * float(M_PI) / 4));
                Rgb c = Pixel(image, int(p.x + .5f), int(p.y + .5f));
                yellow += c.r > 180 && c.g > 150 && c.b < 90;
            }
            samples++;
            shown += centre.r + centre.g + centre.b < 150 && yellow >= 5;
        }
    // a few are crossed by the control mesh's lines or control points
    EXPECT_GE(shown, samples - 4) << "the dots of one evaluation are not in the rings of the other";
}

}  // namespace
}  // namespace abinitio::test
