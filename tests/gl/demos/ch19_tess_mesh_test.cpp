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

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
constexpr float kDisplacement = .06f;  // the demo's default (demos/ch19_tess_mesh.cpp)
const Camera kCamera(kSize, kSize, vec3(15, 145, 0), vec3(0, 0, -5), 30);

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
}  // namespace abinitio::test
