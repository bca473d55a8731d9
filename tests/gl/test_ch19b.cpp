// Probes of chapter 19's Bézier and mesh tessellation demos (secs 19.3, 19.5-19.7): tess-patch is
// shaded exactly where the CPU BezierPatch projects, and follows a dragged control point; the GPU
// teapot covers the region its CPU-tessellated patches project to; bezier-lod makes fewer triangles
// (GL_PRIMITIVES_GENERATED, read from the demo's Status) when the teapot is farther, while the fixed
// level does not, and its sub-quads exceed the maximum level yet cover the whole patch; tess-mesh's
// silhouette is the plain mesh's with zero displacement and grows with it, and its back faces are
// lit in one pass (dark without the reversal). The demos' views and points are repeated here.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "PatchProbes.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"
#include "abinitio/Widgets.h"

namespace abinitio::test {
namespace {

using namespace patches;

const Camera kPatchCamera(kSize, kSize, vec3(-55, 0, 0), vec3(0, -.3f, -4.5f), 30);
const Camera kTeapotCamera(kSize, kSize, vec3(20, -30, 0), vec3(0, 0, -6), 30);
const Camera kCowCamera(kSize, kSize, vec3(15, 145, 0), vec3(0, 0, -5), 30);

bool NotBackground(Rgb p) { return !IsBackground(p); }

// The CPU teapot as the demos place it, projected.
std::vector<bool> TeapotMask(const Camera &camera, bool *ok) {
    std::vector<BezierPatch> teapot;
    std::string error, file = std::string(ABINITIO_SOURCE_DIR) + "/assets/patches/teapot.bpt";
    std::vector<bool> mask(kSize * kSize, false);
    *ok = ReadBezierPatches(file, teapot, &error);
    for (BezierPatch b : teapot) {
        for (auto &row : b.p)
            for (vec3 &q : row) q = .4f * vec3(q.x - .2f, q.z - 1.575f, -q.y);
        std::vector<bool> m = Coverage(b, camera, 8);
        for (size_t k = 0; k < m.size(); k++) mask[k] = mask[k] || m[k];
    }
    return mask;
}

// Pixels of the whole image that pass the test.
template <typename F>
int CountAll(const Image &image, F test) {
    int n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) n += test(Pixel(image, x, y));
    return n;
}

// Runs a demo directly (through a DemoRunner, so it knows its size), delivers the wheel spin after
// a first frame, and returns the triangle count its Status reports after the last frame (-1 if none).
long TrianglesReported(const std::string &id, const std::string &variant, float wheel = 0) {
    std::string error;
    EXPECT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    OffscreenTarget target;
    EXPECT_TRUE(target.Create(kSize, kSize, 0, &error)) << error;
    SetDefaultFramebuffer(target.DrawFramebuffer());
    long n = -1;
    {
        DemoRunner runner;
        EXPECT_TRUE(runner.Start(*FindDemo(id), variant, kSize, kSize, &error)) << error;
        if (runner.demo()) {
            runner.Display(0);
            if (wheel != 0) {
                Event e;
                e.time = .1, e.type = EventType::Wheel, e.spin = wheel;
                runner.Dispatch(e);
            }
            runner.Display(.2);
            std::string s = runner.demo()->Status();
            size_t at = s.find(" triangles");
            if (at != std::string::npos) {
                size_t start = s.find_last_not_of("0123456789", at - 1);
                n = std::stol(s.substr(start == std::string::npos ? 0 : start + 1, at));
            }
        }
        runner.Stop();
    }
    SetDefaultFramebuffer(0);
    return n;
}

// ---------------------------------------------------------------- tess-patch

PROBE_TEST("tess-patch", GpuPatchIsShadedWhereTheCpuPatchProjects) {
    Image image = Render("tess-patch", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<bool> mask = Coverage(DefaultPatch(), kPatchCamera);
    int inside = 0, stray = Count(image, Grow(mask, 2), false, IsBlue);
    int blue = Count(image, Grow(mask, -3), true, IsBlue, &inside);
    EXPECT_GT(inside, 10000) << "the patch covers a good part of the view";
    EXPECT_GT(blue, inside * 8 / 10) << "inside the projection: shaded surface (less the control mesh)";
    EXPECT_LT(stray, 20) << "surface colour outside the projected patch";
    EXPECT_EQ(TrianglesReported("tess-patch", ""), 16 * 16 * 2) << "level 16: 16 x 16 quads";
}

PROBE_TEST("tess-patch", DraggingAControlPointMovesTheGpuSurface) {
    BezierPatch before = DefaultPatch(), after = before;
    vec2 from = ScreenPoint(before.p[1][0], kPatchCamera.fullview, kSize, kSize), to = from + vec2(-30, -90);
    after.p[1][0] = Dragged(before.p[1][0], to, kPatchCamera);
    Image image = Render("tess-patch", "", kSize, kSize, .5, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    std::vector<bool> was = Coverage(before, kPatchCamera), now = Coverage(after, kPatchCamera);
    std::vector<bool> gained(was.size()), lost(was.size());
    std::vector<bool> wasGrown = Grow(was, 3), nowGrown = Grow(now, 3), nowIn = Grow(now, -3),
                      wasIn = Grow(was, -3);
    for (size_t k = 0; k < was.size(); k++)
        gained[k] = nowIn[k] && !wasGrown[k], lost[k] = wasIn[k] && !nowGrown[k];
    int gainedTotal = 0, lostTotal = 0;
    int gainedBlue = Count(image, gained, true, IsBlue, &gainedTotal);
    int lostBlue = Count(image, lost, true, IsBlue, &lostTotal);
    EXPECT_GT(gainedTotal, 300) << "the drag should move the surface visibly";
    EXPECT_GT(gainedBlue, gainedTotal * 8 / 10);
    EXPECT_LT(lostBlue, lostTotal / 10 + 5);
    EXPECT_LT(Count(image, Grow(now, 2), false, IsBlue), 20);
}

PROBE_TEST("tess-patch", LinesVariantDrawsTheTrianglesOverTheShading) {
    Image plain = Render("tess-patch", "", kSize, kSize, 1),
          lines = Render("tess-patch", "lines", kSize, kSize, 1);
    ASSERT_FALSE(plain.Empty() || lines.Empty());
    std::vector<bool> inner = Grow(Coverage(DefaultPatch(), kPatchCamera), -3);
    auto dark = [](Rgb p) { return p.r + p.g + p.b < 200 && p.b > p.r; };
    int inside = 0, wire = Count(lines, inner, true, dark, &inside);
    EXPECT_GT(wire, inside / 10) << "dark-blue triangle edges cover the patch";
    EXPECT_LT(wire, inside * 7 / 10) << "the shading shows between them";
    EXPECT_LT(Count(plain, inner, true, dark), wire / 5);
}

// ---------------------------------------------------------------- teapot

PROBE_TEST("teapot", GpuTeapotCoversTheRegionItsCpuPatchesProject) {
    bool ok = false;
    std::vector<bool> mask = TeapotMask(kTeapotCamera, &ok);
    if (!ok) GTEST_SKIP() << "teapot asset missing";
    Image image = Render("teapot", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    int inside = 0, covered = Count(image, Grow(mask, -2), true, NotBackground, &inside);
    EXPECT_GT(inside, kSize * kSize / 10) << "a plausible size";
    EXPECT_LT(inside, kSize * kSize / 2);
    EXPECT_GT(covered, inside * 99 / 100) << "holes in the GPU teapot";
    EXPECT_LT(Count(image, Grow(mask, 2), false, NotBackground), 30)
        << "teapot pixels outside its projection";
    // no black shading inside the outline (a guard only: llvmpipe hides a NaN normal at a collapsed corner)
    auto black = [](Rgb p) { return p.r + p.g + p.b < 60; };
    EXPECT_LT(Count(image, mask, true, black), 20);
    EXPECT_EQ(TrianglesReported("teapot", ""), 32 * 16 * 16 * 2);
}

PROBE_TEST("teapot", PatchesVariantColoursEachPatch) {
    Image image = Render("teapot", "patches", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // distinct hues (binned coarsely) covering a fair number of pixels each
    std::vector<int> bins(64, 0);
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            if (IsBackground(p) || p.r + p.g + p.b < 90) continue;
            int m = std::max({p.r, p.g, p.b});
            bins[(p.r * 3 / (m + 1)) * 16 + (p.g * 3 / (m + 1)) * 4 + p.b * 3 / (m + 1)]++;
        }
    EXPECT_GE(std::count_if(bins.begin(), bins.end(), [](int n) { return n > 300; }), 5);
}

// ---------------------------------------------------------------- bezier-lod

PROBE_TEST("bezier-lod", FartherTeapotGeneratesFewerTriangles) {
    long nearCount = TrianglesReported("bezier-lod", ""), farCount = TrianglesReported("bezier-lod", "far"),
         dollied = TrianglesReported("bezier-lod", "", -60);  // wheel: 6 units farther
    printf("bezier-lod triangles: near %ld, far variant %ld, dollied %ld\n", nearCount, farCount, dollied);
    EXPECT_GT(nearCount, 4000);
    EXPECT_LT(farCount, nearCount / 2) << "level of detail: a smaller teapot on screen needs fewer triangles";
    EXPECT_LT(dollied, nearCount * 2 / 3);
    EXPECT_GE(farCount, 32 * 2 * 2 * 2) << "at least the minimum level 2";
    // without the control shader the count is the same at any distance
    long fixedNear = TrianglesReported("bezier-lod", "fixed"),
         fixedFar = TrianglesReported("bezier-lod", "fixed", -60);
    EXPECT_EQ(fixedNear, 32 * 16 * 16 * 2);
    EXPECT_EQ(fixedFar, fixedNear);
}

PROBE_TEST("bezier-lod", LodTeapotHasNoCracks) {
    bool ok = false;
    std::vector<bool> mask = TeapotMask(kTeapotCamera, &ok);
    if (!ok) GTEST_SKIP() << "teapot asset missing";
    Image image = Render("bezier-lod", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    int inside = 0, covered = Count(image, Grow(mask, -2), true, NotBackground, &inside);
    EXPECT_GT(covered, inside * 995 / 1000) << "background through the teapot: patches disagree on an edge";
    EXPECT_LT(Count(image, Grow(mask, 2), false, NotBackground), 30);
}

PROBE_TEST("bezier-lod", SubQuadsExceedTheMaximumLevelAndCoverThePatch) {
    long n = TrianglesReported("bezier-lod", "subquads");
    EXPECT_EQ(n, 3 * 3 * 32 * 32 * 2) << "3 x 3 sub-quads at level 32";
    EXPECT_GT(n, 64 * 64 * 2) << "more than one patch at GL_MAX_TESS_GEN_LEVEL 64 gives";
    Image image = Render("bezier-lod", "subquads", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<bool> mask = Coverage(DefaultPatch(), kPatchCamera);
    int inside = 0, blue = Count(image, Grow(mask, -2), true, IsBlue, &inside);
    EXPECT_GT(blue, inside * 99 / 100) << "the sub-quads leave gaps";
    EXPECT_LT(Count(image, Grow(mask, 2), false, IsBlue), 20);
    // the checkerboard: both tints appear, each over a good share of the patch
    auto light = [](Rgb p) { return IsBlue(p) && p.g > 150; };
    int lightCount = Count(image, mask, true, light);
    EXPECT_GT(lightCount, inside / 5);
    EXPECT_LT(lightCount, inside * 4 / 5);
}

PROBE_TEST("bezier-lod", MagnifierShowsTheTriangleEdgesEnlarged) {
    Image image = Render("bezier-lod", "magnifier", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // the display (top left, 140 x 140 from (10, kSize - 150)) shows teapot and dark edge blocks
    int teapot = 0, edge = 0, n = 0;
    for (int y = kSize - 145; y < kSize - 15; y++)
        for (int x = 15; x < 145; x++, n++) {
            Rgb p = Pixel(image, x, y);
            teapot += p.r > p.b && !IsBackground(p);
            edge += p.r + p.g + p.b < 250 && p.r > p.b;
        }
    EXPECT_GT(teapot, n * 9 / 10);
    EXPECT_GT(edge, n / 10) << "edge lines, enlarged";
}

// ---------------------------------------------------------------- tess-mesh

// The cow as the demo places it (fitted into +/-1), projected.
std::vector<bool> CowMask(bool *ok) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    *ok = ReadAsciiObj(std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/spot/spot_triangulated.obj", points,
                       triangles);
    SetUnitSize(points);
    return Rasterize(points, triangles, kCowCamera);
}

PROBE_TEST("tess-mesh", SilhouetteIsThePlainMeshsAndGrowsWithDisplacement) {
    bool ok = false;
    std::vector<bool> mask = CowMask(&ok);
    ASSERT_TRUE(ok);
    Image flat = Render("tess-mesh", "flat", kSize, kSize, 1),
          bumpy = Render("tess-mesh", "", kSize, kSize, 1);
    ASSERT_FALSE(flat.Empty() || bumpy.Empty());
    int inside = 0, covered = Count(flat, Grow(mask, -2), true, NotBackground, &inside);
    EXPECT_GT(inside, 15000);
    EXPECT_GT(covered, inside * 995 / 1000) << "zero displacement: the plain mesh's silhouette";
    EXPECT_LT(Count(flat, Grow(mask, 2), false, NotBackground), 30);
    int flatArea = CountAll(flat, NotBackground), bumpyArea = CountAll(bumpy, NotBackground);
    printf("tess-mesh silhouette: flat %d, displaced %d pixels\n", flatArea, bumpyArea);
    EXPECT_GT(bumpyArea, flatArea * 105 / 100) << "displacement along the normals grows the silhouette";
    EXPECT_GT(Count(bumpy, Grow(mask, -2), true, NotBackground), inside * 995 / 1000)
        << "and never shrinks it";
    EXPECT_GT(Count(bumpy, Grow(mask, 3), false, NotBackground), 500) << "beyond the plain silhouette";
}

PROBE_TEST("tess-mesh", BackFacesAreLitInOnePass) {
    Image lit = Render("tess-mesh", "open", kSize, kSize, 1),
          unlit = Render("tess-mesh", "unlit-backs", kSize, kSize, 1);
    ASSERT_FALSE(lit.Empty() || unlit.Empty());
    auto black = [](Rgb p) { return std::max({p.r, p.g, p.b}) < 45; };
    int litArea = CountAll(lit, NotBackground), unlitArea = CountAll(unlit, NotBackground);
    int litBlack = CountAll(lit, black), unlitBlack = CountAll(unlit, black);
    printf("tess-mesh back faces: reversed %d of %d black, unlit %d of %d black\n", litBlack, litArea,
           unlitBlack, unlitArea);
    EXPECT_GT(litArea, 15000);
    EXPECT_EQ(litArea, unlitArea) << "the same geometry either way";
    EXPECT_GT(unlitBlack, unlitArea / 10) << "the opening shows back faces (dark when not reversed)";
    // where the unreversed back faces are black, the reversed ones are lit (the few black pixels left
    // are front faces turned from the light, black in both)
    int stillBlack = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) stillBlack += black(Pixel(unlit, x, y)) && black(Pixel(lit, x, y));
    EXPECT_LT(stillBlack, unlitBlack / 20) << "reversed normals light the back faces";
    EXPECT_LT(litBlack, unlitBlack / 20);
}

}  // namespace
}  // namespace abinitio::test
