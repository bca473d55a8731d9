// ch19_bezier_lod.cpp — Extending Tessellation Resolution and Level of Detail (book secs 19.5, 19.6)
// The teapot's 32 Bézier patches evaluated on the GPU (sec 19.3) with a tessellation control shader
// that sets each patch's resolution from its size on the screen (the book's 19-Demo-BezierLOD): each
// outer level is the pixel length of that boundary's control polygon over 8 pixels, clamped to 2..32,
// and the inner levels the larger of the opposite outer levels. Neighbouring patches share their
// boundary control points, so they agree on the shared edge's level and no crack opens. The triangles
// are drawn as lines over the shading; dollying away (wheel) makes them fewer and the title bar shows
// the count (a GL_PRIMITIVES_GENERATED query) and the levels' range.
// Sub-quads (sec 19.5) are drawn with uvOffset and uvScale, each at level 32 and tinted in a
// checkerboard, to go beyond one patch's GL_MAX_TESS_GEN_LEVEL.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Magnifier.h"
#include "kit/GpuBezier.h"
#include "kit/PatchViews.h"

using namespace abinitio;
using namespace abinitio::kit;
using namespace abinitio::kit::patch_views;  // kPatch/kTeapot rotation and translation

namespace {
const vec3 background(.95f, .95f, .93f), teapotColor(.85f, .6f, .25f), patchColor(.25f, .45f, .95f),
    wireColor(.25f, .12f, .02f), patchColor2(.45f, .75f, 1);
constexpr int kSubQuadLevel = 32;

class BezierLod : public Demo {
public:
    bool Init() override {
        if (!lod.Init(true) || !fixed.Init(false)) return Fail("cannot build the tessellation shaders");
        std::string error;
        if (!ReadGpuTeapot(patches, &error)) return Fail(error);
        glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
        Reset();
        return true;
    }
    void VariantChanged() override { Reset(); }
    void Resize(int width, int height) override {
        camera.Resize(width, height);
        PlaceMagnifier();
    }
    // Shaded, then the same triangles as lines (only the shaded pass is counted).
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1, 1);
        GLuint triangles = Draw(false);
        glDisable(GL_POLYGON_OFFSET_FILL);
        // 96 lines per side would hide the patch: sub-quads show as a checkerboard instead
        if (!VariantIs("subquads")) {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            Draw(true);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        }
        glDisable(GL_DEPTH_TEST);
        char text[120];
        if (VariantIs("subquads"))
            std::snprintf(text, sizeof(text),
                          "%u triangles: %d x %d sub-quads at level %d = %d per side (max level %d)",
                          triangles, subQuads, subQuads, kSubQuadLevel, subQuads * kSubQuadLevel, maxLevel);
        else if (VariantIs("fixed"))
            std::snprintf(text, sizeof(text), "%u triangles: every patch at level 16", triangles);
        else
            std::snprintf(text, sizeof(text), "%u triangles: level = boundary pixels / %g, 2..32", triangles,
                          double(pixelsPerLevel));
        status = text;
        if (VariantIs("magnifier"))
            magnifier.Display(int2(10, Height() - magnifier.displaySize.i2 - 10), Width(), Height());
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        dragMagnifier = down && VariantIs("magnifier") && magnifier.Hit(x, y);
        if (dragMagnifier)
            magnifier.Down(x, y);
        else
            CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override {
        if (dragMagnifier) magnifier.Drag(x, y);
        CameraMove(camera, x, y, mods);
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        bool finer = key == '=' || key == Key::KeypadAdd, coarser = key == '-' || key == Key::KeypadSubtract;
        if (VariantIs("subquads")) {
            if (finer) subQuads = std::min(4, subQuads + 1);
            if (coarser) subQuads = std::max(1, subQuads - 1);
        } else {
            if (finer) pixelsPerLevel = std::max(2.f, pixelsPerLevel / 2);
            if (coarser) pixelsPerLevel = std::min(64.f, pixelsPerLevel * 2);
        }
    }

private:
    Camera camera{1, 1, kTeapotRotation, kTeapotTranslation, 30};
    std::vector<BezierPatch> patches;
    BezierPatch patch;  // the subquads variant's
    GpuBezier lod, fixed;
    Magnifier magnifier{int2(100, 100), int2(140, 140), 7};
    bool dragMagnifier = false;
    float pixelsPerLevel = 8;
    int subQuads = 3, maxLevel = 64;

    // Draws the variant's patches (shaded, or flat-coloured as lines); returns the triangles made.
    GLuint Draw(bool lines) {
        bool sub = VariantIs("subquads");
        GpuBezier &gpu = sub || VariantIs("fixed") ? fixed : lod;
        gpu.Use(camera.modelview, camera.persp, Width(), Height(), sub ? float(kSubQuadLevel) : 16.f);
        if (&gpu == &lod) SetUniform(gpu.program, "pixelsPerLevel", pixelsPerLevel);
        gpu.Color(lines ? wireColor : teapotColor, !lines);
        gpu.BeginCount();
        if (sub) {
            // sec 19.5: the tessellation is driven by (s, t) alone, so the patch splits into sub-quads;
            // the book's calls: uvScale once, then uvOffset and one patch drawn per sub-quad
            float uvScale = 1.f / subQuads;
            SetUniform(gpu.program, "uvScale", uvScale);
            SetUniform3v(gpu.program, "pts", 16, &patch.p[0][0].x);
            for (int i = 0; i < subQuads; i++)
                for (int j = 0; j < subQuads; j++) {
                    SetUniform(gpu.program, "uvOffset", uvScale * vec2(float(i), float(j)));
                    gpu.Color((i + j) % 2 ? patchColor : patchColor2);
                    glDrawArrays(GL_PATCHES, 0, 4);
                }
        } else
            for (const BezierPatch &b : patches) gpu.Draw(b);
        return gpu.EndCount();
    }
    // The magnifier's window on the body below the lid; its display in the top-left corner, at most
    // 140 pixels (a third of a small framebuffer) of 20 x 20 source pixels.
    void PlaceMagnifier() {
        int w = std::max(1, Width()), h = std::max(1, Height()),
            d = std::clamp(int(.35f * std::min(w, h)), 20, 140);
        magnifier.displaySize = int2(d, d);
        magnifier.blockSize = std::max(1, d / 20);
        magnifier.srcLoc = int2(int(.56f * w), int(.56f * h));
    }
    // The variant's view and settings.
    void Reset() {
        const std::string &v = Variant();
        patch = DefaultGpuPatch();
        pixelsPerLevel = 8;
        subQuads = 3;
        int w = std::max(1, Width()), h = std::max(1, Height());
        if (v == "subquads")
            camera = Camera(w, h, kPatchRotation, kPatchTranslation, 30);
        else
            camera = Camera(w, h, kTeapotRotation, v == "far" ? vec3(0, 0, -15) : kTeapotTranslation, 30);
        PlaceMagnifier();
    }
};

ABINITIO_DEMO(
    BezierLod,
    {.id = "bezier-lod",
     .chapter = 19,
     .section = "19.6",
     .title = "Bezier level of detail: tessellation set from screen size; sub-quads beyond the max level",
     .keys = "drag: rotate (or move the magnifier window); shift-drag: move; wheel: dolly; "
             "+ / -: finer / coarser (pixels per level; sub-quads per side in subquads)",
     .variants = {{"far", "the teapot farther away: fewer triangles"},
                  {"fixed", "no control shader: every patch at level 16"},
                  {"subquads", "one patch as 3 x 3 sub-quads at level 32 (96 per side, beyond the max 64)"},
                  {"magnifier", "the Magnifier enlarges a window of pixels to show the triangle density"}}});

}  // namespace
