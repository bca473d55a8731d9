// ch19_teapot.cpp — The Utah Teapot tessellated on the GPU (book section 19.3, exercise 2)
// Newell's 32 bicubic patches (assets/patches/teapot.bpt) drawn with no vertex buffer at all: for each
// patch the application sends its 16 control points as a uniform array and draws one GL_PATCHES
// primitive; the tessellation evaluation shader computes every point and normal (sec 19.3). Where a
// patch boundary collapses to a point (the lid's knob, the bottom) the shader takes the normal a step
// inside the patch, so the shading has no black spot there. The title bar shows the triangles made.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "kit/GpuBezier.h"
#include "kit/PatchViews.h"

using namespace abinitio;
using namespace abinitio::kit;
using namespace abinitio::kit::patch_views;  // kPatch/kTeapot rotation and translation

namespace {
const vec3 background(.95f, .95f, .93f), teapotColor(.85f, .6f, .25f), wireColor(.35f, .2f, .05f);

// A distinct colour for patch k: hues spaced by the golden angle.
vec3 PatchColor(int k) {
    float h = std::fmod(k * .618034f, 1.f) * 6;
    int i = int(h);
    float f = h - i;
    vec3 c[6] = {vec3(1, f, 0),     vec3(1 - f, 1, 0), vec3(0, 1, f),
                 vec3(0, 1 - f, 1), vec3(f, 0, 1),     vec3(1, 0, 1 - f)};
    return .2f * vec3(1, 1, 1) + .75f * c[i % 6];
}

class Teapot : public Demo {
public:
    bool Init() override {
        if (!gpu.Init(false)) return Fail("cannot build the tessellation shader");
        std::string error;
        if (!ReadGpuTeapot(patches, &error)) return Fail(error);
        VariantChanged();
        return true;
    }
    // Lines are legible at a coarser level.
    void VariantChanged() override { level = VariantIs("lines") ? 8 : 16; }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // One patch primitive per Bézier patch, its control points as the uniform pts.
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        gpu.Use(camera.modelview, camera.persp, Width(), Height(), float(level));
        bool lines = VariantIs("lines"), colours = VariantIs("patches");
        if (lines) glEnable(GL_POLYGON_OFFSET_FILL), glPolygonOffset(1, 1);
        gpu.Color(teapotColor);
        gpu.BeginCount();
        for (size_t k = 0; k < patches.size(); k++) {
            if (colours) gpu.Color(PatchColor(int(k)));
            gpu.Draw(patches[k]);
        }
        GLuint triangles = gpu.EndCount();
        glDisable(GL_POLYGON_OFFSET_FILL);
        if (lines) {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            gpu.Color(wireColor, false);
            for (const BezierPatch &b : patches) gpu.Draw(b);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        }
        glDisable(GL_DEPTH_TEST);
        char text[80];
        std::snprintf(text, sizeof(text), "%zu patches at level %d: %u triangles", patches.size(), level,
                      triangles);
        status = text;
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == '=' || key == Key::KeypadAdd) level = std::min(64, level * 2);
        if (key == '-' || key == Key::KeypadSubtract) level = std::max(2, level / 2);
    }

private:
    Camera camera{1, 1, kTeapotRotation, kTeapotTranslation, 30};
    std::vector<BezierPatch> patches;
    GpuBezier gpu;
    int level = 16;
};

ABINITIO_DEMO(
    Teapot,
    {.id = "teapot",
     .chapter = 19,
     .section = "19.3",
     .title = "Utah teapot: 32 Bezier patches tessellated on the GPU",
     .keys = "drag: rotate; shift-drag: move; wheel: dolly; + / -: tessellation level up / down (2..64)",
     .variants = {{"lines", "the generated triangles (level 8) drawn as lines over the shading"},
                  {"patches", "each of the 32 patches in its own colour"}}});

}  // namespace
