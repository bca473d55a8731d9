// Chapter 15, sec 15.7 (exercise: multiple meshes), demo `mesh-scene`: three meshes in three colours;
// a click-and-drag on one moves only it (picked by its triangles, not a bounding circle), a drag on
// empty space moves the camera (all of them); Delete removes the picked mesh, O adds one, T textures
// it; ctrl-S then ctrl-L (through $ABINITIO_SCENE) restores the same picture; a missing, malformed or
// unreadable scene is reported by file and line and leaves the scene as it was.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "Harness.h"
#include "abinitio/Assets.h"
#include "kit/MeshSceneLayout.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400, kBand = 40;  // the status text is in the top kBand rows
const char *kId = "mesh-scene";
// Where the three meshes' centres are at the start (pixels), left to right: red, green, blue
// (about 80, 200 and 320; y 200).
vec2 StartPixel(int i) {
    using namespace kit::mesh_scene_layout;
    return ScreenPoint(StartPlace(i), StartCamera(kSize, kSize).fullview, kSize, kSize);
}
const float kRedX = StartPixel(0).x, kGreenX = StartPixel(1).x, kBlueX = StartPixel(2).x,
            kMeshY = StartPixel(1).y;

enum Hue { None, Red, Green, Blue, Yellow };

// The mesh colour a pixel belongs to, by its dominant channel (background and text are None).
Hue HueOf(Rgb p) {
    if (p.r > 90 && p.g > 90 && p.b < std::min(p.r, p.g) - 50) return Yellow;
    if (p.r > p.g + 40 && p.r > p.b + 40) return Red;
    if (p.g > p.r + 40 && p.g > p.b + 40) return Green;
    if (p.b > p.r + 40 && p.b > p.g + 30) return Blue;
    return None;
}

struct Region {
    int count = 0;
    float x = 0, y = 0;  // centroid
};
// Pixels of one hue below the text band, and where they are.
Region Find(const Image &image, Hue hue) {
    Region r;
    for (int y = 0; y < kSize - kBand; y++)
        for (int x = 0; x < kSize; x++)
            if (HueOf(Pixel(image, x, y)) == hue) r.count++, r.x += x, r.y += y;
    if (r.count) r.x /= r.count, r.y /= r.count;
    return r;
}
// Pixels of hue in a that differ at all in b.
int Changed(const Image &a, const Image &b, Hue hue) {
    int n = 0;
    for (int y = 0; y < kSize - kBand; y++)
        for (int x = 0; x < kSize; x++)
            n += HueOf(Pixel(a, x, y)) == hue && Distance(Pixel(a, x, y), Pixel(b, x, y)) > 0;
    return n;
}
// Pixels below the text band that differ between a and b.
int Differing(const Image &a, const Image &b) {
    int n = 0;
    for (int y = 0; y < kSize - kBand; y++)
        for (int x = 0; x < kSize; x++) n += Distance(Pixel(a, x, y), Pixel(b, x, y)) > 3;
    return n;
}
Image Scene(const std::string &events = "") { return Render(kId, "", kSize, kSize, 1, events); }
// Press on (x, y), drag by (dx, dy) in four moves 0.02 s apart, release.
std::string Drag(float x, float y, float dx, float dy, double t = .1) {
    return DragScript(vec2(x, y), vec2(x + dx, y + dy), "", true, {t, .02, 4});
}

PROBE_TEST("mesh-scene", ThreeMeshesInThreeColoursSideBySide) {
    Image image = Scene();
    ASSERT_FALSE(image.Empty());
    Region r = Find(image, Red), g = Find(image, Green), b = Find(image, Blue);
    for (Region x : {r, g, b}) EXPECT_GT(x.count, 3000) << "a mesh is missing or tiny";
    EXPECT_LT(r.count + g.count + b.count, kSize * kSize / 2);
    EXPECT_TRUE(r.x < g.x && g.x < b.x) << r.x << " " << g.x << " " << b.x;
    EXPECT_NEAR(r.x, kRedX, 25);
    EXPECT_NEAR(g.x, kGreenX, 25);
    EXPECT_NEAR(b.x, kBlueX, 25);
    for (Region x : {r, g, b}) EXPECT_NEAR(x.y, kMeshY, 30);
}

PROBE_TEST("mesh-scene", DraggingAMeshMovesOnlyThatMesh) {
    Image before = Scene(), after = Scene(Drag(kRedX, kMeshY, 30, -110));
    ASSERT_FALSE(before.Empty() || after.Empty());
    Region r0 = Find(before, Red), r1 = Find(after, Red);
    EXPECT_NEAR(r1.x - r0.x, 30, 12) << "the red mesh did not follow the cursor";
    EXPECT_NEAR(r1.y - r0.y, -110, 15) << "the red mesh did not follow the cursor";
    EXPECT_NEAR(r1.count, r0.count, r0.count / 4) << "moving in the view plane should keep its size";
    EXPECT_EQ(Changed(before, after, Green), 0) << "the green mesh changed";
    EXPECT_EQ(Changed(before, after, Blue), 0) << "the blue mesh changed";
    EXPECT_EQ(Changed(after, before, Green) + Changed(after, before, Blue), 0);
}

PROBE_TEST("mesh-scene", PickingUsesTheTrianglesNotABoundingShape) {
    // Between the green cow's legs (below its belly, above the ground) there is no triangle: a drag
    // there moves the camera, so every mesh moves; on the body it moves only the green one.
    Image before = Scene();
    ASSERT_FALSE(before.Empty());
    // A background pixel, clear of the mesh by 3 pixels, with green within 25 pixels to its left, its
    // right and above: inside the cow's outline (a bounding circle or box would hold it), on no triangle.
    auto green = [&](int x, int y) { return HueOf(Pixel(before, x, y)) == Green; };
    auto clear = [&](int x, int y) {
        for (int dy = -3; dy <= 3; dy++)
            for (int dx = -3; dx <= 3; dx++)
                if (Distance(Pixel(before, x + dx, y + dy), Pixel(before, 2, 2)) > 3) return false;
        return true;
    };
    auto seen = [&](int x, int y, int dx, int dy) {
        for (int k = 1; k <= 25; k++)
            if (green(x + k * dx, y + k * dy)) return true;
        return false;
    };
    float gapX = -1, gapY = -1;
    for (int y = 30; y < kSize - kBand - 30 && gapX < 0; y++)
        for (int x = int(kGreenX) - 60; x < int(kGreenX) + 60 && gapX < 0; x++)
            if (clear(x, y) && seen(x, y, -1, 0) && seen(x, y, 1, 0) && seen(x, y, 0, 1)) gapX = x, gapY = y;
    ASSERT_GT(gapX, 0) << "no gap inside the green cow's outline";
    Image empty = Scene(Drag(200, 330, 60, 0));  // above the meshes: empty
    ASSERT_FALSE(empty.Empty());
    EXPECT_GT(Changed(before, empty, Red), 500) << "a drag on empty space did not move the camera";
    EXPECT_GT(Changed(before, empty, Blue), 500) << "a drag on empty space did not move the camera";
    Image gap = Scene(Drag(gapX, gapY, 60, 0));
    EXPECT_GT(Changed(before, gap, Red), 500) << "the gap under the belly picked a mesh";
    // Where two meshes overlap the nearer one is picked: the mesh O adds stands in front of the green.
    Image opened = Scene("0.1 key O"), dragged = Scene("0.1 key O; " + Drag(200, 200, 0, -80, .2));
    Region y0 = Find(opened, Yellow), y1 = Find(dragged, Yellow);
    EXPECT_GT(Changed(opened, dragged, Yellow), 1000);
    EXPECT_NEAR(y1.y - y0.y, -80, 15) << "the front mesh did not follow the cursor";
    EXPECT_EQ(Changed(opened, dragged, Red) + Changed(opened, dragged, Blue), 0);
}

PROBE_TEST("mesh-scene", DeleteRemovesThePickedMeshOnly) {
    Image before = Scene();
    for (const char *key : {"delete", "X"}) {
        Image after = Scene(std::string("0.1 down 200 200; 0.2 up 200 200; 0.3 key ") + key);
        ASSERT_FALSE(after.Empty());
        EXPECT_LT(Find(after, Green).count, 20) << "the green mesh is still there after " << key;
        EXPECT_EQ(Changed(before, after, Red) + Changed(before, after, Blue), 0) << "others changed: " << key;
    }
    // With nothing picked (a click on empty space), Delete deletes nothing.
    Image none = Scene("0.1 down 10 10; 0.2 up 10 10; 0.3 key delete");
    EXPECT_EQ(Differing(before, none), 0);
}

PROBE_TEST("mesh-scene", OpenAddsAMeshAndTCyclesTheTexture) {
    Image before = Scene(), opened = Scene("0.1 key O");
    ASSERT_FALSE(before.Empty() || opened.Empty());
    EXPECT_LT(Find(before, Yellow).count, 50);
    Region y = Find(opened, Yellow);
    EXPECT_GT(y.count, 3000) << "O did not add a mesh";
    EXPECT_NEAR(y.x, kSize / 2, 30) << "the new mesh is not at the centre";
    // T on the red mesh replaces its colour by the cow's texture (pale with dark patches).
    Image textured = Scene("0.1 down 80 200; 0.2 up 80 200; 0.3 key T");
    ASSERT_FALSE(textured.Empty());
    EXPECT_LT(Find(textured, Red).count, Find(before, Red).count / 4) << "T did not texture the red mesh";
    EXPECT_EQ(Changed(before, textured, Green) + Changed(before, textured, Blue), 0);
    // Four presses go round the cycle (three textures, then none) back to the plain, picked colour.
    Image picked = Scene("0.1 down 80 200; 0.2 up 80 200");
    Image cycled = Scene("0.1 down 80 200; 0.2 up 80 200; 0.3 key T; 0.4 key T; 0.5 key T; 0.6 key T");
    EXPECT_EQ(Differing(picked, cycled), 0);
    EXPECT_GT(Differing(picked, Scene("0.1 down 80 200; 0.2 up 80 200; 0.3 key T; 0.4 key T")), 2000);
}

// Points $ABINITIO_SCENE at a file of the test's own for the rest of the test.
std::string ScenePath(const std::string &name) {
    std::filesystem::create_directories(OutputDir());
    std::string path = std::filesystem::absolute(OutputDir() + "/" + name).string();
    std::filesystem::remove(path);
    setenv("ABINITIO_SCENE", path.c_str(), 1);
    return path;
}

PROBE_TEST("mesh-scene", SaveThenLoadRestoresThePicture) {
    std::string path = ScenePath("mesh-scene-saved.scene");
    // Move the red mesh and texture the blue one, drop the pick (so nothing is tinted), save.
    std::string edit = Drag(kRedX, kMeshY, 20, -100) + "0.3 down 320 200; 0.31 up 320 200; 0.32 key T; " +
                       "0.4 down 10 10; 0.41 up 10 10; ";
    Image edited = Scene(edit), saved = Scene(edit + "0.5 key S ctrl");
    ASSERT_FALSE(edited.Empty() || saved.Empty());
    ASSERT_TRUE(std::filesystem::exists(path)) << "ctrl-S wrote no " << path;
    EXPECT_EQ(Differing(edited, saved), 0);
    Image start = Scene(), loaded = Scene("0.1 key L ctrl");
    ASSERT_FALSE(loaded.Empty());
    EXPECT_GT(Differing(start, edited), 2000) << "the edits changed nothing";
    EXPECT_EQ(Differing(edited, loaded), 0) << "the loaded scene looks different from the saved one";
    // Loading discards what was there: a deleted-then-loaded scene has all three again.
    Image reloaded = Scene("0.1 down 200 200; 0.2 up 200 200; 0.3 key delete; 0.4 key L ctrl");
    EXPECT_EQ(Differing(edited, reloaded), 0);
    unsetenv("ABINITIO_SCENE");
}

// The demo's status line just after the events.
std::string StatusAfter(const std::string &events) {
    return RenderWithStatus(kId, "", kSize, kSize, .2, events).status;
}

PROBE_TEST("mesh-scene", BadScenesAreReportedByFileAndLineAndChangeNothing) {
    std::string path = ScenePath("mesh-scene-bad.scene");
    std::string edit = Drag(kRedX, kMeshY, 20, -100);
    Image edited = Scene(edit);
    // Missing file.
    Image missing = Scene(edit + "0.5 key L ctrl");
    EXPECT_EQ(Differing(edited, missing), 0) << "loading a missing scene changed the picture";
    std::string status = StatusAfter("0.1 key L ctrl");
    EXPECT_NE(status.find(path), std::string::npos) << status;
    // Malformed third line (after a good one), and a good line naming a mesh that is not there.
    std::string good = "\"" + FindAsset("meshes/spot/spot_triangulated.obj") +
                       "\" - 1 1 1  1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1\n";
    std::string spot = FindAsset("meshes/spot/spot_triangulated.obj"),
                matrix = " 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n";
    std::vector<std::pair<std::string, int>> cases = {
        {"abinitio-scene 1\n" + good + good + "oops\n", 4},
        {"abinitio-scene 1\n" + good + "\"/nonexistent/cow.obj\" - 1 1 1" + matrix, 3},
        {"abinitio-scene 1\n\"" + spot + "\" \"/nonexistent/t.png\" 1 1 1" + matrix, 2}};
    for (auto [text, line] : cases) {
        std::ofstream(path) << text;
        Image after = Scene(edit + "0.5 key L ctrl");
        EXPECT_EQ(Differing(edited, after), 0) << "a bad scene changed the picture:\n" << text;
        std::string status = StatusAfter("0.1 key L ctrl");
        std::string where = path + ":" + std::to_string(line) + ":";
        EXPECT_NE(status.find(where), std::string::npos) << "expected " << where << " in: " << status;
        EXPECT_NE(StatusAfter("0.1 key L ctrl; 0.15 key L").find("3 meshes"), std::string::npos)
            << "the list after a failed load";
    }
    unsetenv("ABINITIO_SCENE");
}

PROBE_TEST("mesh-scene", AFailedSaveSaysSoAndKeepsTheOldFile) {
    std::string path = ScenePath("mesh-scene-keep.scene");
    EXPECT_NE(StatusAfter("0.1 key S ctrl").find("saved 3 meshes"), std::string::npos);
    std::ifstream in(path);
    std::string before((std::istreambuf_iterator<char>(in)), {});
    ASSERT_FALSE(before.empty());
    // A target that is a folder cannot be replaced; the message names it.
    std::string folder = OutputDir() + "/mesh-scene-folder.scene";
    std::filesystem::create_directories(folder);
    setenv("ABINITIO_SCENE", folder.c_str(), 1);
    std::string status = StatusAfter("0.1 key S ctrl");
    EXPECT_NE(status.find("not saved"), std::string::npos) << status;
    EXPECT_NE(status.find(folder), std::string::npos) << status;
    std::ifstream again(path);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), {}), before);
    unsetenv("ABINITIO_SCENE");
}

}  // namespace
}  // namespace abinitio::test
