// Probes of wireframe (sec 20.2): the lines lie on the projected torus edges over shaded interiors,
// and the hidden-line variant hides the back edges.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/Torus.h"
#include "kit/WireframeScene.h"
#include "probes/Pixels.h"

namespace abinitio::test {
using namespace abinitio::kit;
namespace {

using namespace probes;

constexpr int kSize = 256;
bool Dark(Rgb p) { return std::max({p.r, p.g, p.b}) < 70; }

bool Blue(Rgb p) { return p.b > p.r + 60 && p.b > 120; }
bool White(Rgb p) { return Near(p, 255, 255, 255, 10); }

PROBE_TEST("wireframe", LinesLieOnProjectedEdgesOverShadedInteriors) {
    Image mixed = Render("wireframe", "", kSize, kSize, 1),
          lines = Render("wireframe", "lines-only", kSize, kSize, 1);
    ASSERT_FALSE(mixed.Empty() || lines.Empty());
    // Every edge's midpoint, projected with the demo's camera, is on a line in the lines-only picture.
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    wireframe_scene::WireframeTorus(points, normals, triangles);
    Camera camera = wireframe_scene::StartCamera(kSize, kSize);
    int onLine = 0, edges = 0;
    for (const int3 &t : triangles)
        for (auto [a, b] : {std::pair(t.i1, t.i2), std::pair(t.i2, t.i3), std::pair(t.i3, t.i1)}) {
            vec2 s = ScreenPoint((points[a] + points[b]) / 2, camera.fullview, kSize, kSize);
            if (s.x < 2 || s.y < 2 || s.x > kSize - 3 || s.y > kSize - 3) continue;
            edges++;
            onLine += DistanceTo(lines, int(s.x), int(s.y), 1, Dark) <= 1;
        }
    printf("wireframe: %d of %d edge midpoints on lines\n", onLine, edges);
    EXPECT_GT(edges, 500);
    EXPECT_GT(onLine, edges * 97 / 100) << "edges without a line";
    int blue = CountPixels(mixed, Blue), dark = CountPixels(mixed, Dark);
    printf("wireframe mixed: blue %d dark %d\n", blue, dark);
    EXPECT_GT(blue, kSize * kSize / 10) << "the polygons are not shaded";
    EXPECT_GT(dark, kSize * kSize / 30) << "no lines over the shading";
    EXPECT_EQ(CountPixels(lines, Blue), 0) << "lines-only shaded its polygons";
    // The torus's interior, away from lines, is the background: many white pixels inside its bounds.
    int whiteInside = 0;
    for (int y = kSize / 4; y < 3 * kSize / 4; y++)
        for (int x = kSize / 4; x < 3 * kSize / 4; x++) whiteInside += White(Pixel(lines, x, y));
    EXPECT_GT(whiteInside, kSize * kSize / 40) << "lines-only interiors are not the background";
}

PROBE_TEST("wireframe", HiddenLineHidesTheBackEdges) {
    Image lines = Render("wireframe", "lines-only", kSize, kSize, 1);
    Image hidden = Render("wireframe", "hidden-line", kSize, kSize, 1);
    ASSERT_FALSE(lines.Empty() || hidden.Empty());
    int all = CountPixels(lines, Dark), front = CountPixels(hidden, Dark);
    printf("wireframe: dark lines-only %d hidden-line %d\n", all, front);
    EXPECT_GT(front, kSize * kSize / 40) << "hidden-line drew no lines";
    EXPECT_LT(front, all * 3 / 4) << "hidden-line did not hide the back edges";
    EXPECT_EQ(CountPixels(hidden, Blue), 0);
}

}  // namespace
}  // namespace abinitio::test
