// Probes of tess-mesh (sec 19.7): the silhouette is the plain mesh's with zero displacement and grows
// with it, and the back faces are lit in one pass (dark without the reversal). The demo's view is
// kit/MeshScene.h's.
//
// Probes of tess-mesh (sec. 19.7) as the book describes it: the displacement follows the height map
// (where the silhouette crosses a high feature of the map it bulges out, where it crosses the flat
// skin it does not), and the texture shows through the uvs (vertices on the texture's dark patches are
// drawn dark, those on its pale skin light).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"
#include "kit/DepthFromTexture.h"
#include "kit/MeshScene.h"
#include "kit/TessScenes.h"
#include "probes/Patch.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace patches;
using namespace probes;

// Not the clear colour: tight, since the cow's pale skin and the rims of its highlights come near it.
bool NotCleared(Rgb p) { return !Near(p, 242, 242, 237, 3); }

const Camera kCowCamera = kit::mesh_scene::StartCamera(kSize, kSize);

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
    int inside = 0, covered = Count(flat, Grow(mask, -2), true, NotCleared, &inside);
    EXPECT_GT(inside, 15000);
    EXPECT_GT(covered, inside * 995 / 1000) << "zero displacement: the plain mesh's silhouette";
    EXPECT_LT(Count(flat, Grow(mask, 2), false, NotCleared), 30);
    int flatArea = CountPixels(flat, NotCleared), bumpyArea = CountPixels(bumpy, NotCleared);
    printf("tess-mesh silhouette: flat %d, displaced %d pixels\n", flatArea, bumpyArea);
    EXPECT_GT(bumpyArea, flatArea * 105 / 100) << "displacement along the normals grows the silhouette";
    EXPECT_GT(Count(bumpy, Grow(mask, -2), true, NotCleared), inside * 995 / 1000) << "and never shrinks it";
    EXPECT_GT(Count(bumpy, Grow(mask, 3), false, NotCleared), 500) << "beyond the plain silhouette";
}

PROBE_TEST("tess-mesh", BackFacesAreLitInOnePass) {
    Image lit = Render("tess-mesh", "open", kSize, kSize, 1),
          unlit = Render("tess-mesh", "unlit-backs", kSize, kSize, 1);
    ASSERT_FALSE(lit.Empty() || unlit.Empty());
    auto black = [](Rgb p) { return std::max({p.r, p.g, p.b}) < 45; };
    int litArea = CountPixels(lit, NotCleared), unlitArea = CountPixels(unlit, NotCleared);
    int litBlack = CountPixels(lit, black), unlitBlack = CountPixels(unlit, black);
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

// Probes of tess-mesh (sec. 19.7) as the book describes it: the displacement follows the height map
// (where the silhouette crosses a high feature of the map it bulges out, where it crosses the flat
// skin it does not), and the texture shows through the uvs (vertices on the texture's dark patches are
// drawn dark, those on its pale skin light).
namespace abinitio::test::maps {
namespace {

constexpr int kSize = 400;
constexpr float kDisplacement = kit::tess_scenes::kMeshDisplacement;  // the demo's default
const Camera kCamera = kit::mesh_scene::StartCamera(kSize, kSize);

bool IsBackground(Rgb p) { return Near(p, 242, 242, 237, 12); }

// The cow as the demo places it (unit size, normals averaged per position), with its texture and the
// height map the demo makes from it.
struct Cow {
    MeshData mesh;
    Image texture, heights;
    bool ok = false;
    Cow() {
        std::string dir = std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/spot/", error;
        ok = ReadAsciiObj(dir + "spot_triangulated.obj", mesh, &error) &&
             ReadImage(dir + "spot_texture.png", texture, &error);
        EXPECT_TRUE(ok) << error;
        if (!ok) return;
        SetVertexNormalsByPosition(mesh.points, mesh.triangles, mesh.normals);
        SetUnitSize(mesh.points);
        heights = kit::DepthFromTexture(texture);
    }
    // The nearest texel of image at uv.
    static const uint8_t *Texel(const Image &image, vec2 uv) {
        int x = std::clamp(int(uv.x * image.width), 0, image.width - 1),
            y = std::clamp(int(uv.y * image.height), 0, image.height - 1);
        return image.At(x, y);
    }
    float Height(size_t i) const { return Texel(heights, mesh.uvs[i])[0] / 255.f; }
    // True if a vertex with some height lands, displaced, within r pixels of screen point q (its bulge
    // may cover q, from wherever on the mesh it is).
    bool RaisedNear(vec2 q, float r) const {
        for (size_t j = 0; j < mesh.points.size(); j++) {
            float h = Height(j);
            vec3 p = mesh.points[j] + kDisplacement * h * mesh.normals[j];
            if (h > 0 && length(ScreenPoint(p, kCamera.fullview, kSize, kSize) - q) < r) return true;
        }
        return false;
    }
};

const Cow &TheCow() {
    static Cow cow;
    return cow;
}

// Over the vertices on the undisplaced silhouette (normal across the line of sight) that are high (at
// least .85) or lie on skin (height 0, and no raised vertex lands near): how many have background
// just outside them in the flat render, and how many of those are covered in the displaced render
// a few pixels out along the projected normal.
struct Bulges {
    int outside = 0, covered = 0;
};
Bulges Measure(const Image &flat, const Image &displaced, bool high) {
    const Cow &cow = TheCow();
    Bulges b;
    for (size_t i = 0; i < cow.mesh.points.size(); i++) {
        if (high ? cow.Height(i) < .85f : cow.Height(i) > 0) continue;
        vec3 p = cow.mesh.points[i], n = cow.mesh.normals[i];
        vec4 e = kCamera.modelview * vec4(p, 1), en = kCamera.modelview * vec4(n, 0);
        vec3 eye(e.x, e.y, e.z), eyeNormal(en.x, en.y, en.z);
        if (std::fabs(dot(normalize(eyeNormal), normalize(eye))) > .15f) continue;
        vec2 s = ScreenPoint(p, kCamera.fullview, kSize, kSize),
             out = ScreenPoint(p + .05f * n, kCamera.fullview, kSize, kSize) - s;
        if (length(out) < 1) continue;
        vec2 q = s + 3.f * normalize(out);  // 3 pixels beyond the silhouette
        int x = int(q.x), y = int(q.y);
        if (x < 1 || y < 1 || x >= kSize - 1 || y >= kSize - 1 || !IsBackground(Pixel(flat, x, y))) continue;
        if (!high && cow.RaisedNear(q, 12)) continue;
        b.outside++;
        b.covered += !IsBackground(Pixel(displaced, x, y));
    }
    return b;
}

PROBE_TEST("tess-mesh", DisplacementFollowsTheHeightMap) {
    ASSERT_TRUE(TheCow().ok);
    Image flat = Render("tess-mesh", "flat", kSize, kSize, 1),
          displaced = Render("tess-mesh", "", kSize, kSize, 1);
    ASSERT_FALSE(flat.Empty() || displaced.Empty());
    // the height reaches 1 on the patches: kDisplacement * 1 is about 5 pixels here
    Bulges high = Measure(flat, displaced, true), skin = Measure(flat, displaced, false);
    std::printf("silhouette 3 px out: high %d of %d covered, skin %d of %d\n", high.covered, high.outside,
                skin.covered, skin.outside);
    EXPECT_GT(high.outside, 10);
    EXPECT_GT(skin.outside, 8);
    EXPECT_GT(high.covered, high.outside * 7 / 10) << "a high feature of the height map should bulge out";
    EXPECT_LE(skin.covered, skin.outside / 10) << "where the height map is 0 the silhouette should not move";
}

PROBE_TEST("tess-mesh", TextureShowsThroughTheUvs) {
    const Cow &cow = TheCow();
    ASSERT_TRUE(cow.ok);
    Image image = Render("tess-mesh", "flat", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // mean brightness at the vertices facing the eye, by the luminance of their texel
    double dark = 0, pale = 0;
    int nDark = 0, nPale = 0;
    for (size_t i = 0; i < cow.mesh.points.size(); i++) {
        vec3 p = cow.mesh.points[i], n = cow.mesh.normals[i];
        vec4 e = kCamera.modelview * vec4(p, 1), en = kCamera.modelview * vec4(n, 0);
        if (dot(normalize(vec3(en.x, en.y, en.z)), -normalize(vec3(e.x, e.y, e.z))) < .6f) continue;
        float l = kit::Luminance(Cow::Texel(cow.texture, cow.mesh.uvs[i]));
        vec2 s = ScreenPoint(p, kCamera.fullview, kSize, kSize);
        Rgb c = Pixel(image, int(s.x), int(s.y));
        if (IsBackground(c)) continue;
        if (l < .35f) dark += c.r + c.g + c.b, nDark++;
        if (l > .85f) pale += c.r + c.g + c.b, nPale++;
    }
    dark /= std::max(nDark, 1), pale /= std::max(nPale, 1);
    std::printf("facing vertices: %d on dark texels (mean %.0f), %d on pale ones (mean %.0f)\n", nDark, dark,
                nPale, pale);
    EXPECT_GT(nDark, 15);
    EXPECT_GT(nPale, 100);
    EXPECT_LT(dark, .5 * pale) << "the texture's dark patches do not show where the uvs put them";
}

}  // namespace
}  // namespace abinitio::test::maps
