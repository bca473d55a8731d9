// Probes of chapter 11's exercise (lights): the red disk is where the light's 3-D point projects; a
// scripted drag on the disk moves the light with the Mover (the disk follows the cursor and the
// highlight moves to the light's new side); a drag elsewhere rotates the camera instead (the disk
// stays on its 3-D point, recomputed here with the same Camera calls); the wheel moves a selected
// light along the view, else dollies; the colored variant lights the sphere red, green and blue;
// the normals variant draws arrows; the magnifier shows uniform blocks, and the M key toggles it.
// The lit object is the smooth face of exercise 10.2 (a skin-coloured face, taller than wide, not a
// sphere), and with multisampling no pixel on the face's silhouette is lit brighter than both the face
// inside it and the background outside it (the lit varyings are centroid, so a pixel half off a
// triangle is not shaded from outside it); the sphere variant's outline, a fold all round, is the probe
// that fails without centroid.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/LightsScene.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;
using namespace abinitio::kit::lights_scene;

// The demo's lights.
const vec3 kLight = kLightSource, kGreenLight = kColoredLightPlaces[1], kBlueLight = kColoredLightPlaces[2];

// The demo's camera, made as the demo makes it (built 1x1, then resized).
Camera DemoCamera() {
    Camera camera = StartCamera();
    camera.Resize(kSize, kSize);
    return camera;
}

vec2 Screen(vec3 p, const Camera &camera) { return ScreenPoint(p, camera.fullview, kSize, kSize); }

// The white specular highlight on the blue sphere (the red disk is not white; the white ring around
// a selected light is outside the sphere, which Find's `onSphere` excludes).
bool IsHighlight(Rgb p) { return std::min({p.r, p.g, p.b}) > 200; }
// The sphere: anything but the background (its lit side is lighter, its unlit side darker).
bool IsSphere(Rgb p) { return Distance(p, Rgb{46, 51, 61}) > 15; }

// The blob of pixels that pass the test; onSphere limits the search to the sphere's disk in the
// initial view (radius about 105 pixels).
template <typename F>
Blob Find(const Image &image, F test, bool onSphere = false) {
    return FindBlobWhere(image, test, [&](int x, int y) {
        return !onSphere || length(vec2(x - kSize / 2.f, y - kSize / 2.f)) < 100;
    });
}

PROBE_TEST("lights", LightsDiskIsAtTheLight) {
    Image image = Render("lights", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    Blob red = Find(image, IsRed);
    vec2 expected = Screen(kLight, DemoCamera());
    EXPECT_GT(red.count, 60) << "no 12-pixel red disk";
    EXPECT_LT(red.count, 160) << "the red disk is too big";
    EXPECT_NEAR(red.centre.x, expected.x, 1.5);
    EXPECT_NEAR(red.centre.y, expected.y, 1.5);
    // the highlight faces the light: upper right of the face's centre
    Blob highlight = Find(image, IsHighlight, true);
    EXPECT_GT(highlight.count, 15) << "no specular highlight";
    EXPECT_GT(highlight.centre.x, kSize / 2 + 15);
    EXPECT_GT(highlight.centre.y, kSize / 2 + 20);
}

PROBE_TEST("lights", LightsDragOnDiskMovesLightAndHighlight) {
    Camera camera = DemoCamera();
    vec2 from = Screen(kLight, camera), to = Screen(vec3(-kLight.x, kLight.y, kLight.z), camera);
    from = vec2(std::round(from.x), std::round(from.y));  // off the exact centre, but on the disk
    Image before = Render("lights", "", kSize, kSize, 1);
    Image after = Render("lights", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(before.Empty());
    ASSERT_FALSE(after.Empty());
    Blob red = Find(after, IsRed);
    EXPECT_GT(red.count, 60);
    // the Mover keeps the grab offset, so the disk's centre lands within a pixel of the drop point
    EXPECT_NEAR(red.centre.x, to.x, 1.5) << "the disk did not follow the drag";
    EXPECT_NEAR(red.centre.y, to.y, 1.5);
    Blob highlight0 = Find(before, IsHighlight, true), highlight1 = Find(after, IsHighlight, true);
    EXPECT_GT(highlight1.count, 15);
    EXPECT_GT(highlight0.centre.x, kSize / 2 + 15) << "the highlight starts on the right";
    EXPECT_LT(highlight1.centre.x, kSize / 2 - 15) << "the highlight did not follow the light to the left";
    EXPECT_NEAR(highlight1.centre.y, highlight0.centre.y, 3) << "the light moved in its view plane";
}

PROBE_TEST("lights", LightsDragElsewhereRotatesCamera) {
    vec2 from(200, 150), to(270, 150);  // on the sphere, far from the light
    Camera camera = DemoCamera();
    camera.MouseDown(from.x, from.y, false, false, false);
    for (int i = 1; i <= 4; i++) camera.MouseDrag(from.x + (to.x - from.x) * i / 4.f, from.y);
    camera.MouseUp();
    vec2 start = Screen(kLight, DemoCamera()), expected = Screen(kLight, camera);
    ASSERT_GT(length(expected - start), 20) << "the test's drag should turn the view visibly";
    Image before = Render("lights", "", kSize, kSize, 1);
    Image after = Render("lights", "", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(after.Empty());
    Blob red = Find(after, IsRed);
    EXPECT_GT(red.count, 60);
    EXPECT_NEAR(red.centre.x, expected.x, 1.5) << "the light's disk left its 3-D point";
    EXPECT_NEAR(red.centre.y, expected.y, 1.5);
    EXPECT_GT(MeanDifference(before, after), .5) << "the view did not change";
    // the sphere itself stays put (rotation about its centre): same silhouette size
    Blob s0 = Find(before, IsSphere), s1 = Find(after, IsSphere);
    EXPECT_NEAR(s1.centre.x, s0.centre.x, 40);
    EXPECT_NEAR(double(s1.count), double(s0.count), .1 * s0.count);
}

PROBE_TEST("lights", LightsWheelMovesSelectedLightElseDollies) {
    vec2 at = Screen(kLight, DemoCamera());
    std::string click = "0.1 down " + std::to_string(at.x) + " " + std::to_string(at.y) + "; 0.2 up " +
                        std::to_string(at.x) + " " + std::to_string(at.y);
    Image before = Render("lights", "", kSize, kSize, 1);
    Image selected = Render("lights", "", kSize, kSize, 1, click);
    Image wheeled = Render("lights", "", kSize, kSize, 1, click + "; 0.3 wheel 8");
    Image dollied = Render("lights", "", kSize, kSize, 1, "0.3 wheel 8");
    ASSERT_FALSE(wheeled.Empty());
    ASSERT_FALSE(dollied.Empty());
    // selected: a ring around the disk; the wheel moves the light along its line of sight, so the
    // disk stays under the cursor while the lighting changes and the sphere does not move
    EXPECT_GT(MeanDifference(before, selected), 0) << "no mark on the selected light";
    Blob red = Find(wheeled, IsRed);
    EXPECT_NEAR(red.centre.x, at.x, 1.5);
    EXPECT_NEAR(red.centre.y, at.y, 1.5);
    Blob s0 = Find(before, IsSphere), s1 = Find(wheeled, IsSphere), s2 = Find(dollied, IsSphere);
    EXPECT_NEAR(double(s1.count), double(s0.count), .05 * s0.count) << "the wheel moved the camera";
    EXPECT_GT(MeanDifference(selected, wheeled), .05) << "moving the light nearer changed nothing";
    // unselected: the wheel dollies the camera, so the sphere's size changes
    EXPECT_GT(std::fabs(double(s2.count - s0.count)), .1 * s0.count) << "the wheel did not dolly";
}

PROBE_TEST("lights", LightsColoredShowsThreeColours) {
    Image image = Render("lights", "colored", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    Camera camera = DemoCamera();
    vec2 disks[] = {Screen(kLight, camera), Screen(kGreenLight, camera), Screen(kBlueLight, camera)};
    int red = 0, green = 0, blue = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            bool nearDisk = false;
            for (vec2 d : disks) nearDisk |= length(vec2(float(x), float(y)) - d) < 12;
            if (nearDisk) continue;
            Rgb p = Pixel(image, x, y);
            red += p.r > 120 && p.g < p.r - 60 && p.b < p.r - 60;
            green += p.g > 120 && p.r < p.g - 60 && p.b < p.g - 60;
            blue += p.b > 120 && p.r < p.b - 60 && p.g < p.b - 60;
        }
    EXPECT_GT(red, 1000) << "no red-lit region on the sphere";
    EXPECT_GT(green, 1000) << "no green-lit region on the sphere";
    EXPECT_GT(blue, 1000) << "no blue-lit region on the sphere";
    // each light's own disk, in its colour
    for (vec2 d : disks) {
        Rgb c = Pixel(image, int(d.x), int(d.y));
        EXPECT_GT(std::max({c.r, c.g, c.b}), 200) << "no disk at " << d.x << ", " << d.y;
    }
}

PROBE_TEST("lights", LightsColoredEachLightDraggable) {
    Camera camera = DemoCamera();
    vec2 from = Screen(kGreenLight, camera), to(from.x + 60, from.y - 200);
    Image image = Render("lights", "colored", kSize, kSize, 1, DragScript(from, to));
    ASSERT_FALSE(image.Empty());
    Blob green = Find(image, IsGreen);
    // the green disk now sits at the drop point (the sphere's green light falls there too, but dimmer)
    Rgb c = Pixel(image, int(std::round(to.x)), int(std::round(to.y)));
    EXPECT_TRUE(c.g > 200 && c.r < 60 && c.b < 60) << "the green disk is not at the drop point";
    Rgb old = Pixel(image, int(std::round(from.x)), int(std::round(from.y)));
    EXPECT_LT(old.g, 100) << "the green disk stayed where it was";
    EXPECT_GT(green.count, 60);
}

bool IsArrow(Rgb p) { return p.r > 180 && p.g > 140 && p.b < 90; }

PROBE_TEST("lights", LightsNormalsVariantDrawsArrows) {
    Image plain = Render("lights", "", kSize, kSize, 1),
          normals = Render("lights", "normals", kSize, kSize, 1);
    ASSERT_FALSE(normals.Empty());
    EXPECT_EQ(Find(plain, IsArrow).count, 0);
    Blob arrows = Find(normals, IsArrow);
    EXPECT_GT(arrows.count, 1500) << "too few arrow pixels";
    // arrows stick out of the silhouette all round: some above, below, left and right of the sphere
    auto any = [&](int x0, int y0, int x1, int y1) {
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++)
                if (IsArrow(Pixel(normals, x, y))) return true;
        return false;
    };
    EXPECT_TRUE(any(180, 305, 220, 345)) << "no arrow above the sphere";
    EXPECT_TRUE(any(180, 55, 220, 95)) << "no arrow below the sphere";
    EXPECT_TRUE(any(95, 180, 125, 220)) << "no arrow left of the face";
    EXPECT_TRUE(any(275, 180, 305, 220)) << "no arrow right of the face";
}

// The demo's magnifier at 400x400 (kit/LightsScene.h): a 144-pixel display at (10, 10), the
// Magnifier's corner, of 8-pixel blocks (18 x 18 pixels).
constexpr int kMagCorner = 10, kMagBlock = kMagnifierBlock;
const int kMagBlocks = MagnifierSide(kSize, kSize) / kMagBlock;

PROBE_TEST("lights", LightsMagnifierShowsBlocks) {
    Image image = Render("lights", "magnifier", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    int uniform = 0, blocks = 0, distinct = 0;
    std::vector<Rgb> seen;
    // inner blocks (the outer ring may carry the frame): each block's interior is one colour
    for (int j = 1; j < kMagBlocks - 1; j++)
        for (int i = 1; i < kMagBlocks - 1; i++) {
            int x0 = kMagCorner + i * kMagBlock, y0 = kMagCorner + j * kMagBlock;
            Rgb c = Pixel(image, x0 + kMagBlock / 2, y0 + kMagBlock / 2);
            bool same = true;
            for (int y = y0 + 1; y < y0 + kMagBlock - 1; y++)
                for (int x = x0 + 1; x < x0 + kMagBlock - 1; x++)
                    same &= Distance(Pixel(image, x, y), c) <= 3;
            blocks++;
            uniform += same;
            bool fresh = true;
            for (Rgb s : seen) fresh &= Distance(s, c) > 12;
            if (fresh) seen.push_back(c), distinct++;
        }
    EXPECT_GT(uniform, blocks * 9 / 10) << "the magnified pixels are not uniform squares";
    EXPECT_GE(distinct, 4) << "the magnifier shows no edge (background, sphere and steps between)";
    // the same spot without the magnifier is the plain sphere and background, not blocks
    Image plain = Render("lights", "", kSize, kSize, 1);
    EXPECT_GT(MeanDifference(plain, image), .5);
}

PROBE_TEST("lights", LightsMKeyTogglesMagnifier) {
    Image plain = Render("lights", "", kSize, kSize, 1),
          magnifier = Render("lights", "magnifier", kSize, kSize, 1);
    Image on = Render("lights", "", kSize, kSize, 1, "0.1 key M");
    Image off = Render("lights", "magnifier", kSize, kSize, 1, "0.1 key M");
    ASSERT_FALSE(on.Empty());
    ASSERT_FALSE(off.Empty());
    EXPECT_GT(MeanDifference(plain, magnifier), .5);
    EXPECT_LT(MeanDifference(on, magnifier), .01) << "M did not show the magnifier";
    EXPECT_LT(MeanDifference(off, plain), .01) << "M did not hide the magnifier";
}

const Rgb kBackground{46, 51, 61};

bool IsBackground(Rgb p) { return Distance(p, kBackground) < 15; }
int Brightness(Rgb p) { return p.r + p.g + p.b; }

PROBE_TEST("lights", LightsLitObjectIsTheSmoothFace) {
    Image image = Render("lights", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize * 4 / 5; x++)  // left of the light's disk
            if (!IsBackground(Pixel(image, x, y)))
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    ASSERT_GT(x1 - x0, 80) << "nothing lit in the middle";
    EXPECT_GT(float(y1 - y0) / float(x1 - x0), 1.25f) << "not a face: as wide as it is tall";
    // the face of 10.2 in its skin colour, lit on the light's side (the right cheek)
    Rgb cheek = Pixel(image, (x0 + 3 * x1) / 4, (y0 + y1) / 2);
    EXPECT_GT(cheek.r, cheek.b + 40) << "not the skin colour";
    EXPECT_GT(cheek.g, cheek.b + 10) << "not the skin colour";
}

// Silhouette pixels (not background, beside a background pixel) brighter by more than 60 (channel
// sum) than both that background pixel and the pixel on the other side, inside the object.
int SilhouetteSpecks(const Image &image, int xMax) {
    int specks = 0;
    const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int y = 2; y < kSize - 2; y++)
        for (int x = 2; x < xMax; x++) {
            Rgb p = Pixel(image, x, y);
            if (IsBackground(p)) continue;
            for (const auto &d : steps) {
                Rgb out = Pixel(image, x + d[0], y + d[1]), in = Pixel(image, x - d[0], y - d[1]);
                if (IsBackground(out) && !IsBackground(in) &&
                    Brightness(p) > std::max(Brightness(in), Brightness(out)) + 60) {
                    specks++;
                    break;
                }
            }
        }
    return specks;
}

PROBE_TEST("lights", LightsSilhouetteHasNoLitSpecks) {
    for (const char *variant : {"", "colored"}) {
        Image image = Render("lights", variant, kSize, kSize, 1);
        ASSERT_FALSE(image.Empty());
        // left of the red disk (the coloured lights' disks are off the face, their rims are not specks)
        EXPECT_LE(SilhouetteSpecks(image, std::string(variant).empty() ? kSize * 4 / 5 : kSize), 2)
            << variant;
    }
}

// The probe that isolates `centroid`: the sphere variant's outline is a fold all round, lit on the
// light's side and dark (ambient only) on the other, on a dark background, under 4x multisampling.
// A pixel the outline half covers is shaded once, at its centre; without centroid that centre lies
// outside the triangle, the normal is extrapolated past the fold to face away from the eye, and the
// two-sided test then lights it from the light behind it: bright specks along the dark outline.
// The sphere's rings put one exactly on its outline, so no visible triangle has a corner turned from the
// eye: inside the triangles the normal never faces away, and only a normal evaluated outside can.
// Checked both ways (llvmpipe, 400x400, 4x): with `centroid` removed from the demo's two shaders
// (temporarily) this test fails with 85 specks along the dark outline; with it there are 0.
PROBE_TEST("lights", LightsSphereOutlineHasNoLitSpecks) {
    Image image = Render("lights", "sphere", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // a sphere, not the face: about as wide as tall, centred
    int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize * 4 / 5; x++)
            if (!IsBackground(Pixel(image, x, y)))
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    ASSERT_GT(x1 - x0, 80) << "no sphere";
    EXPECT_NEAR(float(y1 - y0) / float(x1 - x0), 1.f, .05f) << "not a sphere";
    // its dark side (left, away from the light) is dark inside the outline
    Rgb dark = Pixel(image, x0 + 6, (y0 + y1) / 2);
    EXPECT_LT(Brightness(dark), 200) << "the side away from the light is lit";
    EXPECT_LE(SilhouetteSpecks(image, kSize * 4 / 5), 2);
}

}  // namespace
}  // namespace abinitio::test
