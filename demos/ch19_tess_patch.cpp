// ch19_tess_patch.cpp — Tessellation of a Bézier Patch (book section 19.3, exercise 1)
// Exercise 18.7 moved onto the GPU: no vertex buffer holds the surface. The 16 control points (red
// disks, draggable with the Mover) are a uniform array; each frame draws one GL_PATCHES primitive and
// the tessellation evaluation shader computes the point and normal at every (s, t) the tessellator
// generates, from four curves in s and then one in t (not the coefficient form of sec 18.6). Moving a
// point re-sends 16 uniforms instead of re-tessellating on the CPU. The title bar shows the level and
// the triangles generated (a GL_PRIMITIVES_GENERATED query).
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cstdio>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLXtras.h"
#include "abinitio/Widgets.h"
#include "kit/GpuBezier.h"
#include "kit/PatchViews.h"

using namespace abinitio;
using namespace abinitio::kit;
using namespace abinitio::kit::patch_views;  // kPatch/kTeapot rotation and translation

namespace {
const vec3 background(.95f, .95f, .93f), meshColor(.45f, .45f, .45f), pointColor(.85f, .1f, .1f),
    surfaceColor(.25f, .45f, .95f), wireColor(.05f, .1f, .35f);

class TessPatch : public Demo {
public:
    bool Init() override {
        if (!gpu.Init(false)) return Fail("cannot build the tessellation shader");
        Reset();
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // The GPU-evaluated surface (depth-tested), then the control mesh and points on top.
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        gpu.Use(camera.modelview, camera.persp, Width(), Height(), float(level));  // program and view
        gpu.Color(surfaceColor);
        // Sec. 19.3's calls: a four-sided patch at the default levels (no control shader), its 16
        // control points as the uniform array pts, and one patch drawn (later demos use kit::GpuBezier).
        float outer[] = {float(level), float(level), float(level), float(level)};
        float inner[] = {float(level), float(level)};
        glPatchParameteri(GL_PATCH_VERTICES, 4);
        glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, outer);
        glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, inner);
        SetUniform3v(gpu.program, "pts", 16, &patch.p[0][0].x);
        bool lines = VariantIs("lines");
        // push the fill back so the wireframe drawn over it wins the depth test
        if (lines) glEnable(GL_POLYGON_OFFSET_FILL), glPolygonOffset(1, 1);
        gpu.BeginCount();
        glDrawArrays(GL_PATCHES, 0, 4);
        GLuint triangles = gpu.EndCount();
        glDisable(GL_POLYGON_OFFSET_FILL);
        if (lines) {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            gpu.Color(wireColor, false);
            glDrawArrays(GL_PATCHES, 0, 4);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        }
        char text[80];
        std::snprintf(text, sizeof(text), "level %d: %u triangles from 16 uniform control points", level,
                      triangles);
        status = text;
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.fullview, Width(), Height());
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                if (i < 3) Line(patch.p[i][j], patch.p[i + 1][j], 1.5f, meshColor);
                if (j < 3) Line(patch.p[i][j], patch.p[i][j + 1], 1.5f, meshColor);
            }
        for (auto &row : patch.p)
            for (vec3 &q : row) {
                Disk(q, 12, pointColor);
                if (mover.IsSet(&q)) Disk(q, 20, pointColor, 1, true);
            }
    }
    // Press on a control point grabs it; anywhere else starts a camera drag.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        vec3 *picked = down ? Pick(x, y) : nullptr;
        MoverOrCameraButton(mover, camera, picked, x, y, button, down, mods, Width(), Height());
    }
    // Drags the grabbed point (the next frame sends it as a uniform) or the camera.
    void MouseMove(float x, float y, int mods) override {
        MoverOrCameraMove(mover, camera, x, y, mods, Width(), Height());
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'R') Reset();
        if (key == '=' || key == Key::KeypadAdd) level = std::min(64, level * 2);
        if (key == '-' || key == Key::KeypadSubtract) level = std::max(2, level / 2);
    }

private:
    Camera camera{1, 1, kPatchRotation, kPatchTranslation, 30};
    Mover mover;
    BezierPatch patch;
    GpuBezier gpu;
    int level = 16;

    // The control point under the mouse (the nearest if several), or nullptr.
    vec3 *Pick(float x, float y) {
        vec3 *best = nullptr;
        float bestD = 1e30f;
        for (auto &row : patch.p)
            for (vec3 &q : row) {
                float d = ScreenDSq(x, y, q, camera.fullview, Width(), Height());
                if (MouseOver(x, y, q, camera.fullview, Width(), Height()) && d < bestD) best = &q, bestD = d;
            }
        return best;
    }
    // The initial points, level and view (those of chapter 18's patch demo).
    void Reset() {
        mover.Unset();
        patch = DefaultGpuPatch();
        level = 16;
        camera = Camera(std::max(1, Width()), std::max(1, Height()), kPatchRotation, kPatchTranslation, 30);
    }
};

ABINITIO_DEMO(
    TessPatch,
    {.id = "tess-patch",
     .chapter = 19,
     .section = "19.3",
     .title = "Bezier patch tessellated on the GPU from 16 uniform control points",
     .keys = "drag a control point: move it; drag elsewhere: rotate; shift-drag: move; wheel: dolly; "
             "+ / -: tessellation level up / down (2..64); R: reset",
     .variants = {{"lines", "the generated triangles drawn as lines (glPolygonMode) over the shading"}}});

}  // namespace
