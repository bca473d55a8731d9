// Probes of coons-patch (sec 18.1): the surface reaches its boundary curves and a dragged boundary
// point reshapes it as the CPU CoonsPatch predicts.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "kit/CoonsPatchScene.h"
#include "probes/Patch.h"

namespace abinitio::test {
namespace {

using namespace patches;

using kit::coons_patch_scene::kRing;  // the demo's boundary ring and view
const Camera kCoonsCamera = kit::coons_patch_scene::StartCamera(kSize, kSize);

PROBE_TEST("coons-patch", CoonsPatchReachesItsBoundaryCurves) {
    Image image = Render("coons-patch", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    CoonsPatch coons = CoonsPatch::FromRing(kRing);
    std::vector<bool> mask = Coverage(coons, kCoonsCamera);
    auto isGold = [](Rgb p) { return p.r > p.b + 50 && p.g > p.b + 20; };
    auto isCurve = [](Rgb p) { return p.b > 150 && p.r < 90 && p.g < 150; };
    int inside = 0, gold = Count(image, Grow(mask, -4), true, isGold, &inside);
    EXPECT_GT(inside, 8000);
    EXPECT_GT(gold, inside * 8 / 10);
    EXPECT_LT(Count(image, Grow(mask, 3), false, isGold), 20) << "surface beyond the boundary";
    // along each boundary curve: the curve is drawn there and the surface begins right beside it
    for (const Bezier &c : coons.c)
        for (float t = .1f; t < .95f; t += .1f) {
            vec2 q = ScreenPoint(c.Point(t), kCoonsCamera.fullview, kSize, kSize);
            bool curve = false, surface = false;
            for (int dy = -6; dy <= 6; dy++)
                for (int dx = -6; dx <= 6; dx++) {
                    Rgb p = Pixel(image, int(q.x) + dx, int(q.y) + dy);
                    if (std::abs(dx) <= 2 && std::abs(dy) <= 2) curve |= isCurve(p);
                    surface |= isGold(p);
                }
            EXPECT_TRUE(curve) << "no boundary curve at t " << t;
            EXPECT_TRUE(surface) << "no surface beside the boundary at t " << t;
        }
}

PROBE_TEST("coons-patch", DraggingABoundaryPointReshapesTheSurface) {
    vec3 ring[12];
    std::copy(kRing, kRing + 12, ring);
    vec2 from = ScreenPoint(ring[1], kCoonsCamera.fullview, kSize, kSize), to = from + vec2(-20, -80);
    Image image = Render("coons-patch", "", kSize, kSize, .5, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    ring[1] = Dragged(kRing[1], to, kCoonsCamera);
    std::vector<bool> now = Coverage(CoonsPatch::FromRing(ring), kCoonsCamera),
                      was = Coverage(CoonsPatch::FromRing(kRing), kCoonsCamera);
    auto isGold = [](Rgb p) { return p.r > p.b + 50 && p.g > p.b + 20; };
    std::vector<bool> gained(now.size()), nowIn = Grow(now, -4), wasGrown = Grow(was, 3);
    for (size_t k = 0; k < now.size(); k++) gained[k] = nowIn[k] && !wasGrown[k];
    int total = 0, gold = Count(image, gained, true, isGold, &total);
    EXPECT_GT(total, 200);
    EXPECT_GT(gold, total * 7 / 10);
    EXPECT_LT(Count(image, Grow(now, 3), false, isGold), 20);
}

}  // namespace
}  // namespace abinitio::test
