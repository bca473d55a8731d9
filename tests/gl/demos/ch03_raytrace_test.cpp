// Probes of chapter 3's ray tracer (sec. 3.2-3.3, fig. 3-5): the spheres move; a floor point in a
// sphere's shadow is darker than a lit one nearby; the mirror shows the room; each exercise variant
// changes what the book says it changes; Tab selects the first variant. Where a probe must know
// where something is, it works that out from the demo's scene (kit/RaytraceScene.h); the demo
// reloads its edited shader file.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "Harness.h"
#include "TestFiles.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ShaderFile.h"
#include "kit/RaytraceScene.h"

namespace abinitio::test {
namespace {

using namespace abinitio::kit::raytrace_scene;

// ----- the scene (kit/RaytraceScene.h): where the spheres are at time t, as the demo moves them
struct Spheres {
    vec4 s[3];
};
Spheres SpheresAt(double t, bool bounce = false) {
    Spheres out;
    MoveSpheres(t, bounce, out.s);
    return out;
}
const vec3 eye = kViewPoint, light = kLight;
const float floorY = kFloorY;
const int mirror = kMirror, purple = kPurple;

vec3 Centre(const vec4 &s) { return vec3(s.x, s.y, s.z); }

// The camera's axes, as RayDirection in raytrace.glsl builds them.
struct Camera {
    vec3 forward = normalize(kViewDirection);
    vec3 right = normalize(cross(vec3(0, 1, 0), forward));
    vec3 up = cross(forward, right);
    float h = std::tan(kFieldOfView * float(M_PI) / 360);
};

// The pixel (x, y from the bottom) where point p appears in a w x h picture.
vec2 Project(const vec3 &p, int w, int h) {
    Camera cam;
    vec3 d = p - eye;
    float z = dot(d, cam.forward);
    float nx = dot(d, cam.right) / (z * cam.h * float(w) / float(h)), ny = dot(d, cam.up) / (z * cam.h);
    return vec2((nx + 1) * float(w) / 2 - 0.5f, (ny + 1) * float(h) / 2 - 0.5f);
}

// The on-screen radius in pixels of a sphere (the projected offset of its centre by r along the camera's up).
float ScreenRadius(const vec4 &s, int w, int h) {
    Camera cam;
    vec2 a = Project(Centre(s), w, h), b = Project(Centre(s) + s.w * cam.up, w, h);
    return length(vec3(a.x - b.x, a.y - b.y, 0));
}

// Whether the segment from p to q passes through sphere s.
bool SegmentHits(const vec3 &p, const vec3 &q, const vec4 &s) {
    vec3 v = q - p;
    float len = length(v);
    v = v / len;
    vec3 o = p - Centre(s);
    float b = dot(v, o), disc = b * b - dot(o, o) + s.w * s.w;
    if (disc < 0) return false;
    float t0 = -b - std::sqrt(disc), t1 = -b + std::sqrt(disc);
    return (t0 > 1e-4f && t0 < len) || (t1 > 1e-4f && t1 < len);
}

bool Blocked(const vec3 &p, const vec3 &q, const Spheres &sp) {
    for (const vec4 &s : sp.s)
        if (SegmentHits(p, q, s)) return true;
    return false;
}

// Mean colour of the (2k+1)^2 pixels about (x, y).
struct Mean {
    double r = 0, g = 0, b = 0;
    double Luminance() const { return 0.3 * r + 0.59 * g + 0.11 * b; }
};
Mean MeanAround(const Image &image, vec2 at, int k = 1) {
    Mean m;
    int n = 0, cx = int(std::lround(at.x)), cy = int(std::lround(at.y));
    for (int y = cy - k; y <= cy + k; y++)
        for (int x = cx - k; x <= cx + k; x++, n++) {
            Rgb p = Pixel(image, x, y);
            m.r += p.r, m.g += p.g, m.b += p.b;
        }
    m.r /= n, m.g /= n, m.b /= n;
    return m;
}
std::string Str(const Mean &m) {
    return "(" + std::to_string(int(m.r)) + ", " + std::to_string(int(m.g)) + ", " +
           std::to_string(int(m.b)) + ")";
}

// The colour the mirror shows at its centre: the yellow wall behind the eye.
bool Yellowish(const Mean &m) { return m.r > m.b + 60 && m.g > m.b + 50; }
bool Bluish(const Mean &m) { return m.b > m.r + 50 && m.b > m.g + 30; }

constexpr int W = 256, H = 256;

// ----- probes

PROBE_TEST("raytrace", RayTraceSpheresMoveOverTime) {
    Image a = Render("raytrace", "", W, H, 0), b = Render("raytrace", "", W, H, 1);
    ASSERT_FALSE(a.Empty());
    ASSERT_FALSE(b.Empty());
    EXPECT_GT(MeanDifference(a, b), 2.0) << "frames one second apart should differ (the spheres revolve)";
    // The purple sphere's centre at t = 0 is no longer covered by it a second later (it moved 60 degrees).
    vec2 p = Project(Centre(SpheresAt(0).s[purple]), W, H);
    Mean before = MeanAround(a, p), after = MeanAround(b, p);
    EXPECT_GT(std::abs(before.r - after.r) + std::abs(before.g - after.g) + std::abs(before.b - after.b), 60)
        << "purple sphere's old place: " << Str(before) << " then " << Str(after);
}

PROBE_TEST("raytrace", RayTraceShadowedFloorIsDarkerThanLitFloor) {
    Image image = Render("raytrace", "", W, H, 0);
    ASSERT_FALSE(image.Empty());
    Spheres sp = SpheresAt(0);
    // A floor point's state: shadowed by the mirror sphere (1), lit (0), or unusable (-1) — hidden
    // from the eye, off screen, near a checker edge, or near a shadow edge (the probe averages 3x3 pixels).
    auto state = [&](float x, float z) {
        auto frac = [](float v) { return v - std::floor(v); };
        if (frac(x) < 0.15f || frac(x) > 0.85f || frac(z) < 0.15f || frac(z) > 0.85f) return -1;
        int s = -2;
        for (float dx : {-0.1f, 0.f, 0.1f})
            for (float dz : {-0.1f, 0.f, 0.1f}) {
                vec3 p(x + dx, floorY, z + dz);
                if (Blocked(eye, p, sp)) return -1;
                vec2 q = Project(p, W, H);
                if (q.x < 3 || q.y < 3 || q.x > W - 4 || q.y > H - 4) return -1;
                int here = SegmentHits(p, light, sp.s[mirror]) ? 1 : Blocked(p, light, sp) ? -1 : 0;
                if (s == -2) s = here;
                if (here != s || here < 0) return -1;
            }
        return s;
    };
    auto parity = [](float x, float z) { return int(std::floor(x) + std::floor(z)) & 1; };
    bool found = false;
    vec3 shadow, lit;
    for (float x = -2.8f; x < 2.8f && !found; x += 0.1f)
        for (float z = -2.8f; z < 2.8f && !found; z += 0.1f)
            if (state(x, z) == 1) shadow = vec3(x, floorY, z), found = true;
    ASSERT_TRUE(found) << "no visible floor point in the mirror sphere's shadow: has the scene changed?";
    float best = 1e9f;
    for (float x = -2.8f; x < 2.8f; x += 0.1f)
        for (float z = -2.8f; z < 2.8f; z += 0.1f)
            if (state(x, z) == 0 && parity(x, z) == parity(shadow.x, shadow.z)) {
                float d = length(vec3(x, floorY, z) - shadow);
                if (d < best) best = d, lit = vec3(x, floorY, z);
            }
    ASSERT_LT(best, 1e9f) << "no visible lit floor point on a tile of the same shade";
    Mean dark = MeanAround(image, Project(shadow, W, H)), bright = MeanAround(image, Project(lit, W, H));
    EXPECT_LT(dark.Luminance(), 0.6 * bright.Luminance())
        << "shadow at " << shadow << " " << Str(dark) << ", lit at " << lit << " " << Str(bright);
    EXPECT_GT(dark.Luminance(), 15) << "ambient light keeps shadows from being black";
}

PROBE_TEST("raytrace", RayTraceMirrorReflectsTheRoom) {
    Image image = Render("raytrace", "", W, H, 0);
    ASSERT_FALSE(image.Empty());
    vec4 m = SpheresAt(0).s[mirror];
    vec2 c = Project(Centre(m), W, H);
    float r = ScreenRadius(m, W, H);
    // The mirror is silver, yet its centre shows the yellow wall behind the eye, its left the red
    // left wall and its right the green right wall.
    Mean centre = MeanAround(image, c), left = MeanAround(image, vec2(c.x - 0.6f * r, c.y)),
         right = MeanAround(image, vec2(c.x + 0.6f * r, c.y));
    EXPECT_TRUE(Yellowish(centre)) << "mirror centre " << Str(centre);
    EXPECT_TRUE(left.r > left.g + 60 && left.r > left.b + 60) << "mirror's left " << Str(left);
    EXPECT_TRUE(right.g > right.r + 40 && right.g > right.b + 40) << "mirror's right " << Str(right);
    // A matte sphere shows its own colour at its centre.
    Mean p = MeanAround(image, Project(Centre(SpheresAt(0).s[purple]), W, H));
    EXPECT_TRUE(p.b > p.g + 60 && p.r > p.g) << "purple sphere " << Str(p);
}

TEST(Probe, RayTraceMirrorsVariantReflectsFromEverySphere) {
    Image plain = Render("raytrace", "", W, H, 0), mirrors = Render("raytrace", "mirrors", W, H, 0);
    ASSERT_FALSE(plain.Empty());
    ASSERT_FALSE(mirrors.Empty());
    // The purple sphere, matte by default, now mirrors the yellow wall at its centre.
    vec2 c = Project(Centre(SpheresAt(0).s[purple]), W, H);
    Mean before = MeanAround(plain, c), after = MeanAround(mirrors, c);
    EXPECT_GT(after.g - before.g, 40) << "purple sphere's centre " << Str(before) << " -> " << Str(after);
    EXPECT_LT(after.b, before.b) << "purple sphere's centre " << Str(before) << " -> " << Str(after);
    // Walls are not mirrors: a floor point in front of everything is unchanged.
    vec2 f = Project(vec3(0, floorY, 0), W, H);
    EXPECT_LT(Distance(Pixel(plain, int(f.x), int(f.y)), Pixel(mirrors, int(f.x), int(f.y))), 6);
}

TEST(Probe, RayTraceGlassVariantShowsTheRoomBehindUpsideDown) {
    Image plain = Render("raytrace", "", W, H, 0), glass = Render("raytrace", "glass", W, H, 0);
    ASSERT_FALSE(plain.Empty());
    ASSERT_FALSE(glass.Empty());
    vec4 m = SpheresAt(0).s[mirror];
    vec2 c = Project(Centre(m), W, H);
    float r = ScreenRadius(m, W, H);
    Mean centre = MeanAround(glass, c), mirrorCentre = MeanAround(plain, c);
    // Through the glass the blue back wall shows, where the mirror showed the yellow wall behind the eye.
    EXPECT_TRUE(Bluish(centre)) << "glass centre " << Str(centre);
    EXPECT_TRUE(Yellowish(mirrorCentre)) << "mirror centre " << Str(mirrorCentre);
    // A lens turns the room over: the floor (below the sphere) appears in its upper part, the wall
    // (above the sphere) in its lower part.
    Mean top = MeanAround(glass, vec2(c.x, c.y + 0.7f * r)),
         bottom = MeanAround(glass, vec2(c.x, c.y - 0.5f * r));
    Mean above = MeanAround(glass, vec2(c.x, c.y + 1.3f * r)),
         below = MeanAround(glass, vec2(c.x, c.y - 1.3f * r));
    EXPECT_TRUE(Bluish(above)) << "back wall above the sphere " << Str(above);
    EXPECT_FALSE(Bluish(below)) << "floor below the sphere " << Str(below);
    EXPECT_FALSE(Bluish(top)) << "the glass's upper part should show the floor " << Str(top);
    EXPECT_TRUE(Bluish(bottom)) << "the glass's lower part should show the wall " << Str(bottom);
}

TEST(Probe, RayTraceBounceVariantChangesTheMirrorsHeight) {
    const double t0 = 0, t1 = kBouncePeriod / 2;  // on the floor, at the top
    int resting = 0, highest = 0;
    for (bool bounce : {false, true}) {
        const char *variant = bounce ? "bounce" : "";
        Image a = Render("raytrace", variant, W, H, t0), b = Render("raytrace", variant, W, H, t1);
        ASSERT_FALSE(a.Empty());
        ASSERT_FALSE(b.Empty());
        vec2 ca = Project(Centre(SpheresAt(t0, bounce).s[mirror]), W, H);
        vec2 cb = Project(Centre(SpheresAt(t1, bounce).s[mirror]), W, H);
        // Wherever the mirror is, its centre shows the yellow wall behind the eye.
        EXPECT_TRUE(Yellowish(MeanAround(a, ca))) << variant << " t=" << t0 << " " << Str(MeanAround(a, ca));
        EXPECT_TRUE(Yellowish(MeanAround(b, cb))) << variant << " t=" << t1 << " " << Str(MeanAround(b, cb));
        if (bounce) {
            resting = int(ca.y), highest = int(cb.y);
            EXPECT_FALSE(Yellowish(MeanAround(b, ca))) << "the mirror has left the floor";
        } else {
            EXPECT_LT(std::abs(ca.y - cb.y), 1) << "orbiting keeps the height";
        }
    }
    EXPECT_GT(highest - resting, H / 4) << "the bounce should lift the sphere well up the picture";
}

PROBE_TEST("raytrace", RayTraceTabSelectsMirrorsVariant) {
    Image tabbed = Render("raytrace", "", W, H, 0.2, "0.1 key Tab");
    Image mirrors = Render("raytrace", "mirrors", W, H, 0.2), plain = Render("raytrace", "", W, H, 0.2);
    ASSERT_FALSE(tabbed.Empty());
    EXPECT_EQ(MeanDifference(tabbed, mirrors), 0) << "Tab should switch to the first variant, mirrors";
    EXPECT_GT(MeanDifference(tabbed, plain), 0.5) << "and mirrors should look different from the default";
}

// The demo itself watches its file: a broken edit shows in its status, a fix clears it.
TEST(Probe, RayTraceDemoReloadsItsShaderFile) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    TempFolder dir("abinitio-raytrace-reload");
    std::string path = dir.path + "/raytrace.glsl";
    std::ifstream in(std::string(ABINITIO_SOURCE_DIR) + "/demos/shaders/raytrace.glsl");
    std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(good.empty());
    WriteFile(path, good, 0);
    ScopedEnv env("ABINITIO_SHADER_DIR", dir.path);
    QuietShaderErrors quiet;
    RenderTarget target;
    ASSERT_TRUE(target.Create(64, 64, 0, &error)) << error;
    SetDefaultFramebuffer(target.DrawFramebuffer());
    {
        DemoRunner runner, reference;
        ASSERT_TRUE(runner.Start(*FindDemo("raytrace"), "", 64, 64, &error)) << error;
        runner.Display(0);
        EXPECT_EQ(runner.demo()->Status(), "");
        // Break it: the status names the file and line, and the last good shader goes on drawing.
        std::string broken = good;
        broken.replace(broken.find("void main() {"), 13, "void main() { @");
        WriteFile(path, broken, 10);
        runner.Display(1);
        EXPECT_NE(runner.demo()->Status().find("raytrace.glsl: compile error at line"), std::string::npos)
            << runner.demo()->Status();
        Image kept = target.Read();
        // A demo started now cannot build the file, so it runs the embedded copy (the same good code).
        ASSERT_TRUE(reference.Start(*FindDemo("raytrace"), "", 64, 64, &error)) << error;
        EXPECT_NE(reference.demo()->Status().find("using the built-in copy"), std::string::npos)
            << reference.demo()->Status();
        reference.Display(1);
        EXPECT_EQ(MeanDifference(kept, target.Read()), 0) << "the last good shader still draws";
        reference.Display(2);
        Image normal = target.Read();
        // A visible change: every colour turns to its negative, and the status clears.
        std::string negative = good;
        negative.replace(negative.find("pColor = vec4(clamp("), 20, "pColor = vec4(1 - clamp(");
        WriteFile(path, negative, 20);
        runner.Display(2);
        EXPECT_EQ(runner.demo()->Status(), "");
        Image inverted = target.Read();
        int wrong = 0;
        for (int y = 0; y < 64; y += 4)
            for (int x = 0; x < 64; x += 4) {
                Rgb a = Pixel(normal, x, y), b = Pixel(inverted, x, y);
                wrong += std::abs(a.r + b.r - 255) > 1 || std::abs(a.g + b.g - 255) > 1 ||
                         std::abs(a.b + b.b - 255) > 1;
            }
        EXPECT_EQ(wrong, 0) << "pixels of the edited shader that are not the negative of the original";
    }
    SetDefaultFramebuffer(0);
}

}  // namespace
}  // namespace abinitio::test
