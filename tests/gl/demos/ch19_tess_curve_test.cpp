// Probes of tess-curve (sec 19.4): the status counts L isoline segments as the resolution keys change
// L; the curve's pixels lie on the CPU Bezier's projection, before and after a control point is
// dragged. The demo's view and curve are kit/TessScenes.h's.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Bezier.h"
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"
#include "kit/TessScenes.h"
#include "probes/Tess.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kCurveSize = 400;
const Camera kCurveCamera = kit::tess_scenes::CurveCamera(kCurveSize, kCurveSize);
const Bezier kCurve(kit::tess_scenes::kCurvePoints[0], kit::tess_scenes::kCurvePoints[1],
                    kit::tess_scenes::kCurvePoints[2], kit::tess_scenes::kCurvePoints[3]);

bool IsCurve(Rgb p) { return p.b > p.r + 60 && p.b > p.g + 40; }

vec2 CurveScreen(vec3 p) { return ScreenPoint(p, kCurveCamera.fullview, kCurveSize, kCurveSize); }

// Pixel distance from q to the projected polyline of n chords (n = 0: the curve itself, finely).
float DistanceToCurve(vec2 q, const Bezier &curve, int n) {
    std::vector<vec3> points;
    curve.Polyline(n ? n : 400, points);
    float best = 1e30f;
    for (size_t i = 0; i + 1 < points.size(); i++) {
        vec2 a = CurveScreen(points[i]), b = CurveScreen(points[i + 1]), ab = b - a;
        float t = std::clamp(dot(q - a, ab) / std::max(dot(ab, ab), 1e-6f), 0.f, 1.f);
        best = std::min(best, length(q - (a + t * ab)));
    }
    return best;
}

// Checks the image's curve pixels lie on the curve's projected res-chord polyline (and near the curve
// itself), and that the curve is drawn all along (but under the control points' disks).
void ExpectCurve(const Image &image, const Bezier &curve, int res) {
    int curvePixels = 0, stray = 0, farFromCurve = 0;
    for (int y = 0; y < kCurveSize; y++)
        for (int x = 0; x < kCurveSize; x++) {
            if (!IsCurve(Pixel(image, x, y))) continue;
            curvePixels++;
            vec2 q(x + .5f, y + .5f);
            stray += DistanceToCurve(q, curve, res) > 1.5f;
            farFromCurve += DistanceToCurve(q, curve, 0) > 3;
        }
    EXPECT_GT(curvePixels, 300);
    EXPECT_EQ(stray, 0) << "curve pixels off the " << res << "-segment projection";
    EXPECT_EQ(farFromCurve, 0) << "curve pixels off the Bezier";
    int missing = 0;
    for (int k = 0; k <= 100; k++) {
        vec2 q = CurveScreen(curve.Point(k / 100.f));
        // The disks and the control polygon are drawn over the curve.
        bool under = false;
        for (int i = 0; i < 4; i++) under = under || length(CurveScreen(curve.p[i]) - q) < 10;
        for (int i = 0; i < 3; i++) {
            vec2 a = CurveScreen(curve.p[i]), ab = CurveScreen(curve.p[i + 1]) - a;
            float t = std::clamp(dot(q - a, ab) / dot(ab, ab), 0.f, 1.f);
            under = under || length(q - (a + t * ab)) < 3;
        }
        if (under) continue;
        bool found = false;
        for (int dy = -1; dy <= 1 && !found; dy++)
            for (int dx = -1; dx <= 1 && !found; dx++)
                found = IsCurve(Pixel(image, int(q.x) + dx, int(q.y) + dy));
        missing += !found;
    }
    EXPECT_EQ(missing, 0) << "points of the curve not drawn";
}

PROBE_TEST("tess-curve", SegmentCountFollowsTheResolutionKeys) {
    auto segments = [](int n) { return "res " + std::to_string(n) + ": " + std::to_string(n) + " segments"; };
    EXPECT_EQ(RunWithKeys("tess-curve", "", 64).status, segments(24));
    std::vector<std::string> down8(8, kMinus);
    EXPECT_EQ(RunWithKeys("tess-curve", "", 64, down8).status, segments(16));
    down8.push_back(kDouble);
    EXPECT_EQ(RunWithKeys("tess-curve", "", 64, down8).status, segments(32));
    EXPECT_EQ(RunWithKeys("tess-curve", "", 64, {kHalve, kHalve, kHalve, kHalve, kHalve}).status,
              segments(1));
}

PROBE_TEST("tess-curve", CurvePixelsLieOnTheCpuBezier) {
    Shown run = RunWithKeys("tess-curve", "", kCurveSize);
    ASSERT_FALSE(run.image.Empty());
    ExpectCurve(run.image, kCurve, 24);
    // At 4 segments the GPU draws 4 chords, visibly off the curve between their ends.
    Shown coarse = RunWithKeys("tess-curve", "", kCurveSize, {kHalve, kHalve, kMinus, kMinus});
    ASSERT_EQ(coarse.status, "res 4: 4 segments");
    int offCurve = 0;
    for (int y = 0; y < kCurveSize; y++)
        for (int x = 0; x < kCurveSize; x++)
            if (IsCurve(Pixel(coarse.image, x, y))) {
                vec2 q(x + .5f, y + .5f);
                EXPECT_LT(DistanceToCurve(q, kCurve, 4), 1.5f);
                offCurve += DistanceToCurve(q, kCurve, 0) > 4;
            }
    EXPECT_GT(offCurve, 20) << "4 chords should stray from the curve";
}

PROBE_TEST("tess-curve", DraggingAControlPointMovesTheTessellatedCurve) {
    vec2 from = CurveScreen(kCurve.p[2]), to = from + vec2(40, -150);
    std::string script = "0.05 down " + std::to_string(from.x) + " " + std::to_string(from.y);
    for (int i = 1; i <= 4; i++) {
        vec2 q = lerp(from, to, i / 4.f);
        script +=
            "; " + std::to_string(.05 + .05 * i) + " move " + std::to_string(q.x) + " " + std::to_string(q.y);
    }
    script += "; 0.35 up " + std::to_string(to.x) + " " + std::to_string(to.y);
    Image image = Render("tess-curve", "", kCurveSize, kCurveSize, .5, script);
    ASSERT_FALSE(image.Empty());
    // The Mover keeps the point in the plane through it facing the head-on camera.
    vec3 a, b, hit;
    ScreenLine(to.x, to.y, kCurveCamera.modelview, kCurveCamera.persp, kCurveSize, kCurveSize, a, b);
    ASSERT_TRUE(LinePlaneIntersect(a, b, kCurve.p[2], vec3(0, 0, 1), hit));
    Bezier moved = kCurve;
    moved.p[2] = hit;
    ExpectCurve(image, moved, 24);
}

}  // namespace
}  // namespace abinitio::test
