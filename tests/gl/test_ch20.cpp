// Chapter 20: the geometry-shader demos. tri-geo: one triangle in, four out (GL_PRIMITIVES_GENERATED)
// and three differently coloured faces seen; wireframe: lines on every projected edge, shaded interiors,
// background interiors when lines only, fewer lines when hidden; silhouette: the outline is traced and
// the lines stay near it; quad-interp: the two-triangle half kinks along its diagonal, the bilinear half
// does not; normals-debug: outlines on the surface and normals sticking out past its silhouette.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "kit/Torus.h"
#include "Harness.h"
#include "abinitio/Camera.h"

namespace abinitio::test {
using namespace abinitio::kit;
namespace {

constexpr int kSize = 256;

bool Dark(Rgb p) { return std::max({p.r, p.g, p.b}) < 70; }
int Count(const Image &image, bool (*f)(Rgb)) {
    int n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) n += f(Pixel(image, x, y));
    return n;
}
// Chebyshev distance (up to limit) from (x, y) to the nearest pixel for which f holds; limit+1 if none.
template <class F>
int DistanceTo(const Image &image, int x, int y, int limit, F f) {
    for (int d = 0; d <= limit; d++)
        for (int dy = -d; dy <= d; dy++)
            for (int dx = -d; dx <= d; dx++) {
                if (std::max(std::abs(dx), std::abs(dy)) != d) continue;
                int u = x + dx, v = y + dy;
                if (u >= 0 && v >= 0 && u < image.width && v < image.height && f(Pixel(image, u, v)))
                    return d;
            }
    return limit + 1;
}

// ---------------------------------------------------------------- tri-geo

PROBE_TEST("tri-geo", OneTriangleInFourOutAsThreeVisibleFaces) {
    // Run the demo directly, so its own GL_PRIMITIVES_GENERATED count (its Status) can be read.
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    OffscreenTarget target;
    ASSERT_TRUE(target.Create(kSize, kSize, 0, &error)) << error;
    std::unique_ptr<Demo> demo = FindDemo("tri-geo")->create();
    ASSERT_TRUE(demo->Init()) << demo->Error();
    demo->Resize(kSize, kSize);
    glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
    glViewport(0, 0, kSize, kSize);
    demo->Display(1);
    EXPECT_NE(demo->Status().find("1 triangle in, 4 out"), std::string::npos) << demo->Status();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    Image image = Render("tri-geo", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    int green = 0, blue = 0, cyan = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            green += p.g > p.r + 50 && p.g > p.b + 50;
            blue += p.b > p.r + 50 && p.b > p.g + 50;
            cyan += p.g > p.r + 40 && p.b > p.r + 40 && std::abs(p.g - p.b) < 30;
        }
    printf("tri-geo faces: green %d blue %d cyan %d\n", green, blue, cyan);
    EXPECT_GT(green, 800) << "the green face is missing";
    EXPECT_GT(blue, 800) << "the blue face is missing";
    EXPECT_GT(cyan, 800) << "the cyan face is missing";
}

PROBE_TEST("tri-geo", BipyramidExerciseDiffersAndCountsSix) {
    Image tet = Render("tri-geo", "", kSize, kSize, 1), bi = Render("tri-geo", "bipyramid", kSize, kSize, 1);
    ASSERT_FALSE(tet.Empty() || bi.Empty());
    // The corner text differs ("4 out" vs "6 out"): only the top rows.
    double diff = 0;
    for (int y = kSize - 30; y < kSize; y++)
        for (int x = 0; x < kSize; x++) diff += Distance(Pixel(tet, x, y), Pixel(bi, x, y));
    EXPECT_GT(diff, 500) << "the count in the corner did not change";
}

// ---------------------------------------------------------------- wireframe

bool Blue(Rgb p) { return p.b > p.r + 60 && p.b > 120; }
bool White(Rgb p) { return Near(p, 255, 255, 255, 10); }

PROBE_TEST("wireframe", LinesLieOnProjectedEdgesOverShadedInteriors) {
    Image mixed = Render("wireframe", "", kSize, kSize, 1),
          lines = Render("wireframe", "lines-only", kSize, kSize, 1);
    ASSERT_FALSE(mixed.Empty() || lines.Empty());
    // Every edge's midpoint, projected with the demo's camera, is on a line in the lines-only picture.
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    Torus(24, 12, 1, .4f, points, normals, triangles);
    Camera camera(kSize, kSize, vec3(35, 20, 0), vec3(0, 0, -6), 30);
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
    int blue = Count(mixed, Blue), dark = Count(mixed, Dark);
    printf("wireframe mixed: blue %d dark %d\n", blue, dark);
    EXPECT_GT(blue, kSize * kSize / 10) << "the polygons are not shaded";
    EXPECT_GT(dark, kSize * kSize / 30) << "no lines over the shading";
    EXPECT_EQ(Count(lines, Blue), 0) << "lines-only shaded its polygons";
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
    int all = Count(lines, Dark), front = Count(hidden, Dark);
    printf("wireframe: dark lines-only %d hidden-line %d\n", all, front);
    EXPECT_GT(front, kSize * kSize / 40) << "hidden-line drew no lines";
    EXPECT_LT(front, all * 3 / 4) << "hidden-line did not hide the back edges";
    EXPECT_EQ(Count(hidden, Blue), 0);
}

// ---------------------------------------------------------------- silhouette

bool Background95(Rgb p) { return Near(p, 242, 242, 237, 6); }

PROBE_TEST("silhouette", LinesTraceTheOutlineNotTheInterior) {
    Image image = Render("silhouette", "", kSize, kSize, 1);
    Image only = Render("silhouette", "lines-only", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty() || only.Empty());
    int line = 0, nearOutline = 0, boundary = 0, traced = 0, cow = 0;
    for (int y = 1; y < kSize - 1; y++)
        for (int x = 1; x < kSize - 1; x++) {
            Rgb p = Pixel(image, x, y);
            if (Background95(p)) continue;
            cow++;
            if (Dark(p)) {
                line++;
                nearOutline += DistanceTo(image, x, y, 6, Background95) <= 6;
            }
            if (DistanceTo(image, x, y, 1, Background95) == 1) {  // on the outline of the whole figure
                boundary++;
                traced += DistanceTo(image, x, y, 1, Dark) <= 1;  // the line's own edge is blended
            }
        }
    printf("silhouette: cow %d line %d nearOutline %d boundary %d traced %d\n", cow, line, nearOutline,
           boundary, traced);
    EXPECT_GT(cow, kSize * kSize / 8);
    EXPECT_GT(line, 300);
    EXPECT_GT(traced, boundary * 9 / 10) << "the outline is not traced";
    EXPECT_GT(nearOutline, line * 2 / 3) << "lines run across the interior";
    EXPECT_LT(line, cow / 5) << "too much of the cow is line";
    // Lines only: the same lines over the background, no shaded surface.
    int shaded = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) shaded += Blue(Pixel(only, x, y));
    EXPECT_EQ(shaded, 0);
    EXPECT_GT(Count(only, Dark), line / 2);  // (line also counts the darkest shading)
}

// ---------------------------------------------------------------- quad-interp

double Luma(Rgb p) { return .3 * p.r + .59 * p.g + .11 * p.b; }

// Largest |second difference| of brightness along rows, over pixels of [x0, x1) whose neighbours
// (11 wide, 5 high) are all clearly quad, not background or its antialiased edge, and how many exceed 3.
std::pair<double, int> Kinks(const Image &image, int x0, int x1) {
    auto inQuad = [&](int x, int y) {
        for (int dy = -2; dy <= 2; dy++)
            for (int dx = -5; dx <= 5; dx++)
                if (Distance(Pixel(image, x + dx, y + dy), {46, 51, 61}) < 20) return false;
        return true;
    };
    double worst = 0;
    int n = 0;
    for (int y = 3; y < image.height - 3; y++)
        for (int x = std::max(x0, 6); x < std::min(x1, image.width - 6); x++) {
            if (!inQuad(x, y)) continue;
            // across two pixels, so the 8-bit rounding of a smooth gradient stays small
            double s = std::fabs(Luma(Pixel(image, x - 2, y)) - 2 * Luma(Pixel(image, x, y)) +
                                 Luma(Pixel(image, x + 2, y)));
            worst = std::max(worst, s);
            n += s > 3;
        }
    return {worst, n};
}

PROBE_TEST("quad-interp", TwoTrianglesCreaseAlongTheDiagonalBilinearDoesNot) {
    Image image = Render("quad-interp", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    auto [splitWorst, splitKinks] = Kinks(image, 0, kSize / 2);
    auto [bilinearWorst, bilinearKinks] = Kinks(image, kSize / 2, kSize);
    printf("quad-interp: split worst %.1f kinks %d; bilinear worst %.1f kinks %d\n", splitWorst, splitKinks,
           bilinearWorst, bilinearKinks);
    EXPECT_GT(splitKinks, 40) << "no crease along the two-triangle diagonal";
    EXPECT_LT(bilinearKinks, splitKinks / 8) << "the bilinear quad has a crease too";
    EXPECT_GT(splitWorst, 2 * bilinearWorst);
    // Both halves are the same quad: similar brightness overall.
    Image textured = Render("quad-interp", "textured", kSize, kSize, 1);
    ASSERT_FALSE(textured.Empty());
    EXPECT_GT(MeanDifference(image, textured), 5) << "the textured variant shows no texture";
}

// ---------------------------------------------------------------- normals-debug

bool Yellow(Rgb p) { return p.r > 180 && p.g > 180 && p.b < 90; }
bool Green(Rgb p) { return p.g > 180 && p.r < 90 && p.b < 90; }
bool Magenta(Rgb p) { return p.r > 180 && p.b > 180 && p.g < 90; }
bool Backdrop(Rgb p) { return Near(p, 46, 51, 61, 6); }

PROBE_TEST("normals-debug", NormalsStickOutOfTheSilhouette) {
    Image image = Render("normals-debug", "", kSize, kSize, 1);
    Image surface = Render("normals-debug", "", kSize, kSize, 1, "0.1 key O; 0.1 key N");  // surface only
    Image vertex = Render("normals-debug", "vertex-normals", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty() || surface.Empty() || vertex.Empty());
    int outside = 0, greenOn = 0, yellowOn = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            bool off = Backdrop(Pixel(surface, x, y));
            outside += Yellow(p) && off;
            yellowOn += Yellow(p) && !off;
            greenOn += Green(p) && !off;
        }
    printf("normals-debug: yellow outside %d inside %d, green on surface %d\n", outside, yellowOn, greenOn);
    EXPECT_EQ(Count(surface, Yellow) + Count(surface, Green), 0) << "O and N did not turn the lines off";
    EXPECT_GT(outside, 80) << "no normals stick out past the silhouette";
    EXPECT_GT(yellowOn, 80);
    EXPECT_GT(greenOn, kSize * kSize / 50) << "no triangle outlines";
    EXPECT_EQ(Count(image, Magenta), 0);
    EXPECT_GT(Count(vertex, Magenta), 100) << "the vertex-normals variant shows no vertex normals";
}

}  // namespace
}  // namespace abinitio::test
