// Probes of chapter 19's tess-terrain, tess-sphere, tess-shapes and tess-curve demos: the primitives
// GL_PRIMITIVES_GENERATED counted (shown in each demo's status) are what the level implies (quads:
// 2 L^2 triangles, isolines: L segments) as the keys change it; the terrain is displaced (its flat
// variant covers exactly the projected quad, the default does not) and both are bump-mapped; the
// globe's silhouette is a circle of the radius the camera predicts and it is textured (ocean and land);
// the cylinder's and torus's silhouettes are where densely sampled CPU copies of the shader's functions
// project; the curve's pixels lie on the CPU Bezier's projection, before and after a control point is
// dragged.
// The demos' views are repeated here; the silhouette tests fail if they drift.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Bezier.h"
#include "abinitio/Camera.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/Widgets.h"

namespace abinitio::test {
namespace {

constexpr float kPi = 3.14159265f;

// A demo's picture and status after key presses, each followed by a frame.
struct DemoRun {
    Image image;
    std::string status;
};

// Runs a demo headless (4x MSAA, as Render), pressing keys (GLFW codes, with mods) after the first frame.
DemoRun RunWithKeys(const std::string &id, const std::string &variant, int size,
                    const std::vector<std::pair<int, int>> &keys = {}) {
    DemoRun run;
    std::string error;
    if (!MakeHeadlessContextCurrent(Profile::Core, &error)) {
        ADD_FAILURE() << error;
        return run;
    }
    EnableDebugOutput();
    while (glGetError() != GL_NO_ERROR) {
    }
    ResetGLErrorCount();
    OffscreenTarget target;
    if (!target.Create(size, size, 4, &error)) {
        ADD_FAILURE() << error;
        return run;
    }
    SetDefaultFramebuffer(target.DrawFramebuffer());
    {
        DemoRunner runner;
        BindDefaultFramebuffer();
        if (!runner.Start(*FindDemo(id), variant, size, size, &error)) {
            ADD_FAILURE() << error;
        } else {
            runner.Display(0);
            for (auto [key, mods] : keys) {
                Event e;
                e.type = EventType::Key, e.key = key, e.mods = mods;
                runner.Dispatch(e);
                runner.Display(0);
            }
            glFinish();
            run.image = target.Read();
            run.status = runner.demo()->Status();
        }
    }
    PrintGLErrors("after run");
    EXPECT_EQ(GLErrorCount(), 0) << id << ":" << variant << " raised GL errors";
    SetDefaultFramebuffer(0);
    return run;
}

const std::pair<int, int> kMinus{'-', 0}, kPlus{'=', 0}, kHalve{'-', ModShift}, kDouble{'=', ModShift};

// "level L: 2L^2 triangles", as the quad demos' status reads.
std::string QuadStatus(int level) {
    return "level " + std::to_string(level) + ": " + std::to_string(2 * level * level) + " triangles";
}

// Covered pixels: those not the background colour (read from the lower-left corner).
std::vector<bool> Coverage(const Image &image, int tolerance = 12) {
    std::vector<bool> covered(size_t(image.width) * image.height);
    Rgb background = Pixel(image, 0, 0);
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            covered[size_t(y) * image.width + x] = Distance(Pixel(image, x, y), background) > tolerance;
    return covered;
}

// Pixels set in a but with no pixel of b within r (a square neighbourhood).
int Outside(const std::vector<bool> &a, const std::vector<bool> &b, int size, int r) {
    int n = 0;
    for (int y = 0; y < size; y++)
        for (int x = 0; x < size; x++) {
            if (!a[size_t(y) * size + x]) continue;
            bool near = false;
            for (int dy = -r; dy <= r && !near; dy++)
                for (int dx = -r; dx <= r && !near; dx++) {
                    int u = x + dx, v = y + dy;
                    near = u >= 0 && v >= 0 && u < size && v < size && b[size_t(v) * size + u];
                }
            n += !near;
        }
    return n;
}

int Count(const std::vector<bool> &mask) { return int(std::count(mask.begin(), mask.end(), true)); }

// ---------------------------------------------------------------- tess-terrain

constexpr int kTerrainSize = 256;
const Camera kTerrainCamera(kTerrainSize, kTerrainSize, vec3(-55, 0, 0), vec3(0, .1f, -4.8f), 30);

PROBE_TEST("tess-terrain", TerrainTriangleCountFollowsTheLevelKeys) {
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64).status, QuadStatus(32));
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64, {kHalve}).status, QuadStatus(16));
    EXPECT_EQ(RunWithKeys("tess-terrain", "wireframe", 64).status, QuadStatus(16))
        << "wireframe starts coarser";
    EXPECT_EQ(RunWithKeys("tess-terrain", "flat", 64, {kHalve, kPlus}).status, QuadStatus(17));
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64, {kDouble, kPlus}).status, QuadStatus(64))
        << "64 is the most";
    EXPECT_EQ(RunWithKeys("tess-terrain", "", 64, {kHalve, kHalve, kHalve, kHalve, kHalve, kMinus}).status,
              QuadStatus(1))
        << "1 is the least";
}

// The flat variant covers the projected quad [-1,1]^2 exactly; the displaced terrain rises above it.
PROBE_TEST("tess-terrain", FlatVariantIsTheQuadAndTheDefaultIsDisplaced) {
    Image flat = Render("tess-terrain", "flat", kTerrainSize, kTerrainSize, 0);
    Image terrain = Render("tess-terrain", "", kTerrainSize, kTerrainSize, 0);
    ASSERT_FALSE(flat.Empty());
    ASSERT_FALSE(terrain.Empty());
    // The quad's projection: inside all four edges of the (convex) projected corners.
    vec2 c[4];
    const vec3 corners[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    for (int i = 0; i < 4; i++)
        c[i] = ScreenPoint(corners[i], kTerrainCamera.fullview, kTerrainSize, kTerrainSize);
    std::vector<bool> quad(size_t(kTerrainSize) * kTerrainSize);
    for (int y = 0; y < kTerrainSize; y++)
        for (int x = 0; x < kTerrainSize; x++) {
            vec2 p(x + .5f, y + .5f);
            bool in = true;
            for (int i = 0; i < 4; i++) {
                vec2 e = c[(i + 1) % 4] - c[i], d = p - c[i];
                in = in && e.x * d.y - e.y * d.x > 0;
            }
            quad[size_t(y) * kTerrainSize + x] = in;
        }
    std::vector<bool> flatCover = Coverage(flat), terrainCover = Coverage(terrain);
    ASSERT_GT(Count(quad), 10000) << "the quad should fill much of the view";
    EXPECT_LT(Outside(flatCover, quad, kTerrainSize, 1), 5) << "flat variant outside the projected quad";
    EXPECT_LT(Outside(quad, flatCover, kTerrainSize, 1), 5)
        << "projected quad not covered by the flat variant";
    // Displacement along +z lifts the terrain up the screen: it covers pixels above the quad's far edge.
    int above = Outside(terrainCover, quad, kTerrainSize, 2);
    EXPECT_GT(above, 300) << "the default terrain should rise above the flat quad";
    EXPECT_GT(MeanDifference(flat, terrain), 10);
}

// Fig. 19-2's "flat, bump-mapped": with no displacement (heightScale 0) the bump map still shades the
// quad, so turning it off (B) changes the picture about as much as it does on the displaced terrain;
// and the bumps tilted away from the eye stay lit (two-sided lighting must not flip them to black).
PROBE_TEST("tess-terrain", FlatVariantIsStillBumpMapped) {
    Image flatBump = RunWithKeys("tess-terrain", "flat", kTerrainSize).image;
    Image flatPlain = RunWithKeys("tess-terrain", "flat", kTerrainSize, {{'B', 0}}).image;
    Image terrainBump = RunWithKeys("tess-terrain", "", kTerrainSize).image;
    Image terrainPlain = RunWithKeys("tess-terrain", "", kTerrainSize, {{'B', 0}}).image;
    ASSERT_FALSE(flatBump.Empty());
    ASSERT_FALSE(flatPlain.Empty());
    double flatChange = MeanDifference(flatBump, flatPlain),
           terrainChange = MeanDifference(terrainBump, terrainPlain);
    // Over the whole picture, about half of it sky; both change by about 3 a channel (0 on the
    // flat quad when heightScale also scaled the bump normal).
    EXPECT_GT(flatChange, 1.5) << "a height scale of 0 cancelled the bump normal";
    EXPECT_GT(flatChange, terrainChange / 2)
        << "the flat quad's bumps are much fainter than the terrain's (" << terrainChange << ")";
    // A bump normal tilted away from the eye is still on the upper side: lit, not flipped to black.
    for (const Image *image : {&flatBump, &terrainBump}) {
        int black = 0;
        for (int y = 0; y < image->height; y++)
            for (int x = 0; x < image->width; x++) {
                Rgb c = Pixel(*image, x, y);
                black += std::max({c.r, c.g, c.b}) < 30;
            }
        EXPECT_LT(black, 10) << (image == &flatBump ? "flat" : "terrain") << ": near-black pixels " << black;
    }
}

// ---------------------------------------------------------------- tess-sphere

constexpr int kSphereSize = 256;
const Camera kSphereCamera(kSphereSize, kSphereSize, vec3(0, 0, 0), vec3(0, 0, -5), 30);

PROBE_TEST("tess-sphere", SphereTriangleCountFollowsTheLevelKeys) {
    EXPECT_EQ(RunWithKeys("tess-sphere", "", 64).status, QuadStatus(48));
    EXPECT_EQ(RunWithKeys("tess-sphere", "wireframe", 64).status, QuadStatus(24))
        << "wireframe starts coarser";
    std::vector<std::pair<int, int>> down16(16, kMinus);
    EXPECT_EQ(RunWithKeys("tess-sphere", "texture", 64, down16).status, QuadStatus(32));
    down16.push_back(kHalve);
    EXPECT_EQ(RunWithKeys("tess-sphere", "", 64, down16).status, QuadStatus(16));
}

// The silhouette's distance from the projected centre along 720 rays: where each ray leaves the last
// covered pixel (found from outside in, so dark pixels inside the disc cannot pass for background).
std::vector<float> SilhouetteRadii(const std::vector<bool> &covered, int size) {
    vec2 centre = ScreenPoint(vec3(0, 0, 0), kSphereCamera.fullview, size, size);
    std::vector<float> radii;
    for (int k = 0; k < 720; k++) {
        float a = 2 * kPi * k / 720;
        for (float r = size / 2.f - 1; r > 0; r -= .25f) {
            int x = int(std::floor(centre.x + r * std::cos(a))),
                y = int(std::floor(centre.y + r * std::sin(a)));
            if (covered[size_t(y) * size + x]) {
                radii.push_back(r);
                break;
            }
        }
    }
    return radii;
}

// A unit sphere 5 away under a 30-degree view: radius (H/2) tan(asin(1/5)) / tan(15 degrees).
float PredictedSphereRadius() {
    return kSphereSize / 2.f * std::tan(std::asin(1 / 5.f)) / std::tan(15 * kPi / 180);
}

PROBE_TEST("tess-sphere", UndisplacedGlobeIsRoundAndTextured) {
    Image image = Render("tess-sphere", "texture", kSphereSize, kSphereSize, 0);
    ASSERT_FALSE(image.Empty());
    std::vector<float> radii = SilhouetteRadii(Coverage(image), kSphereSize);
    float r = PredictedSphereRadius();
    ASSERT_EQ(radii.size(), 720u);
    for (float d : radii) ASSERT_NEAR(d, r, 1.5f) << "silhouette pixel off the predicted circle";
    // Textured: blue ocean and green or brown land both cover a good share of the disc.
    int ocean = 0, land = 0, disc = 0;
    for (int y = 0; y < kSphereSize; y++)
        for (int x = 0; x < kSphereSize; x++) {
            vec2 q(x + .5f, y + .5f);
            if (length(q - vec2(kSphereSize / 2.f, kSphereSize / 2.f)) > r - 3) continue;
            disc++;
            Rgb p = Pixel(image, x, y);
            ocean += p.b > p.r + 30 && p.b > p.g + 20;
            land += (p.g > p.b + 15 || p.r > p.b + 15);
        }
    EXPECT_GT(ocean, disc / 5) << "too little ocean";
    EXPECT_GT(land, disc / 10) << "too little land";
}

// Displacement only raises the ground: the default's silhouette contains the undisplaced circle and
// reaches beyond it where mountains meet the limb, but no farther than the displacement allows.
PROBE_TEST("tess-sphere", DisplacedGlobeRisesAboveTheSphere) {
    Image plain = Render("tess-sphere", "texture", kSphereSize, kSphereSize, 0);
    Image earth = Render("tess-sphere", "", kSphereSize, kSphereSize, 0);
    ASSERT_FALSE(plain.Empty());
    ASSERT_FALSE(earth.Empty());
    std::vector<bool> plainCover = Coverage(plain), earthCover = Coverage(earth);
    EXPECT_LT(Outside(plainCover, earthCover, kSphereSize, 1), 3) << "displacement pulled the ground in";
    int beyond = Outside(earthCover, plainCover, kSphereSize, 1);
    EXPECT_GT(beyond, 20) << "no mountains above the limb";
    std::vector<float> radii = SilhouetteRadii(earthCover, kSphereSize);
    float r = PredictedSphereRadius();
    for (float d : radii) ASSERT_LT(d, 1.08f * r + 2) << "higher than an 8% displacement";
    EXPECT_GT(MeanDifference(plain, earth), 2) << "bump and displacement change the shading";
}

// ---------------------------------------------------------------- tess-shapes

constexpr int kShapeSize = 256;
const Camera kShapeCamera(kShapeSize, kShapeSize, vec3(25, 0, 0), vec3(0, 0, -6.8f), 30);

// The shader's cylinder or torus at (u, v), repeated on the CPU.
vec3 ShapePoint(bool torus, float u, float v) {
    float a = 2 * kPi * u, ca = std::cos(a), sa = -std::sin(a);
    if (!torus) return vec3(ca, -1 + 2 * v, sa);
    float b = 2 * kPi * v;
    vec3 n(std::cos(b) * ca, std::sin(b), std::cos(b) * sa);
    return vec3(ca, 0, sa) + .4f * n;
}

// The pixels a dense sampling of the shape projects to.
std::vector<bool> PredictedShape(bool torus) {
    std::vector<bool> mask(size_t(kShapeSize) * kShapeSize);
    const int nu = 1500, nv = 600;
    for (int i = 0; i <= nu; i++)
        for (int j = 0; j <= nv; j++) {
            vec2 q = ScreenPoint(ShapePoint(torus, float(i) / nu, float(j) / nv), kShapeCamera.fullview,
                                 kShapeSize, kShapeSize);
            int x = int(std::floor(q.x)), y = int(std::floor(q.y));
            if (x >= 0 && y >= 0 && x < kShapeSize && y < kShapeSize) mask[size_t(y) * kShapeSize + x] = true;
        }
    return mask;
}

PROBE_TEST("tess-shapes", ShapeTriangleCountFollowsTheLevelKeys) {
    EXPECT_EQ(RunWithKeys("tess-shapes", "", 64).status, QuadStatus(32));
    EXPECT_EQ(RunWithKeys("tess-shapes", "torus", 64, {kHalve}).status, QuadStatus(16));
    EXPECT_EQ(RunWithKeys("tess-shapes", "", 64, {kMinus, kMinus}).status, QuadStatus(30));
}

PROBE_TEST("tess-shapes", CylinderAndTorusSilhouettesAreWhereTheyProject) {
    for (bool torus : {false, true}) {
        Image image = Render("tess-shapes", torus ? "torus" : "", kShapeSize, kShapeSize, 0);
        ASSERT_FALSE(image.Empty());
        std::vector<bool> covered = Coverage(image), predicted = PredictedShape(torus),
                          other = PredictedShape(!torus);
        ASSERT_GT(Count(predicted), 8000);
        EXPECT_LT(Outside(covered, predicted, kShapeSize, 1), 8)
            << (torus ? "torus" : "cylinder") << ": stray";
        EXPECT_LT(Outside(predicted, covered, kShapeSize, 1), 8)
            << (torus ? "torus" : "cylinder") << ": missing";
        // and the other shape's silhouette does not fit
        EXPECT_GT(Outside(covered, other, kShapeSize, 1) + Outside(other, covered, kShapeSize, 1), 1000);
    }
}

// The torus's hole: along the screen's vertical centre line, background between the near tube and the
// far one (the hole seen through at 25 degrees), where the cylinder is solid.
PROBE_TEST("tess-shapes", TorusHasAHole) {
    Image torus = Render("tess-shapes", "torus", kShapeSize, kShapeSize, 0);
    Image cylinder = Render("tess-shapes", "", kShapeSize, kShapeSize, 0);
    ASSERT_FALSE(torus.Empty());
    ASSERT_FALSE(cylinder.Empty());
    vec2 centre = ScreenPoint(vec3(0, 0, 0), kShapeCamera.fullview, kShapeSize, kShapeSize);
    Rgb bg = Pixel(torus, 0, 0);
    EXPECT_LT(Distance(Pixel(torus, int(centre.x), int(centre.y)), bg), 12)
        << "the hole shows the background";
    EXPECT_GT(Distance(Pixel(cylinder, int(centre.x), int(centre.y)), bg), 12)
        << "the cylinder is in the way";
}

// ---------------------------------------------------------------- tess-curve

constexpr int kCurveSize = 400;
const Camera kCurveCamera(kCurveSize, kCurveSize, vec3(0, 0, 0), vec3(0, 0, -6), 30);
const Bezier kCurve(vec3(-1.2f, -.6f, 0), vec3(-.6f, .9f, .3f), vec3(.7f, .8f, -.3f), vec3(1.1f, -.5f, 0));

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
    std::vector<std::pair<int, int>> down8(8, kMinus);
    EXPECT_EQ(RunWithKeys("tess-curve", "", 64, down8).status, segments(16));
    down8.push_back(kDouble);
    EXPECT_EQ(RunWithKeys("tess-curve", "", 64, down8).status, segments(32));
    EXPECT_EQ(RunWithKeys("tess-curve", "", 64, {kHalve, kHalve, kHalve, kHalve, kHalve}).status,
              segments(1));
}

PROBE_TEST("tess-curve", CurvePixelsLieOnTheCpuBezier) {
    DemoRun run = RunWithKeys("tess-curve", "", kCurveSize);
    ASSERT_FALSE(run.image.Empty());
    ExpectCurve(run.image, kCurve, 24);
    // At 4 segments the GPU draws 4 chords, visibly off the curve between their ends.
    DemoRun coarse = RunWithKeys("tess-curve", "", kCurveSize, {kHalve, kHalve, kMinus, kMinus});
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
