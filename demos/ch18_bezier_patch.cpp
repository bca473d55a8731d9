// ch18_bezier_patch.cpp — Exercise: the Bézier patch (book section 18.7, with secs 18.2-18.6)
// A bicubic Bézier patch from 16 control points (red disks, the book's default grid with the boundary
// raised) that the mouse drags with the Mover, its control mesh in grey, the surface shaded as
// res x res quadrilaterals (each split into two triangles; core profile has no GL_QUADS). The vertex
// buffer is written through glMapBuffer, as the exercise asks, whenever a point moves (never from
// Display). Points come from the control points by de Casteljau (sec. 18.2). The two evaluations of
// sec. 18.6 are compared in the picture: at a grid of (s, t) a dark dot marks the de Casteljau point
// and a yellow ring the coefficient-matrix point (C = M B M), each ring round its dot, and the
// largest difference (~1e-7) is printed in the lower left (and in the title bar).
// Differs from the book: no GL_QUADS in the core profile, so each quadrilateral is two triangles.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Text.h"
#include "abinitio/Texture.h"  // FindAsset
#include "abinitio/Widgets.h"
#include "kit/PatchRenderer.h"
#include "kit/PatchViews.h"

using namespace abinitio;
using namespace abinitio::kit;
using namespace abinitio::kit::patch_views;  // kPatch/kTeapot rotation and translation

namespace {

const vec3 background(.95f, .95f, .93f), meshColor(.45f, .45f, .45f), pointColor(.85f, .1f, .1f),
    surfaceColor(.25f, .45f, .95f), lineColor(.1f, .2f, .7f), teapotColor(.85f, .6f, .25f),
    casteljauColor(.1f, .1f, .1f), coefficientColor(1, .85f, 0);
// The sub-patches' colours, by sub-patch index a + 2b (BezierPatch::Subdivide).
const vec3 subColors[4] = {vec3(1, .55f, .1f), vec3(.2f, .75f, .25f), vec3(.25f, .45f, .95f),
                           vec3(.65f, .3f, .85f)};

// The book's default control points (sec. 18.7): a grid in x, y with the boundary raised to z = .5.
BezierPatch DefaultPatch() {
    const float vals[] = {-.75f, -.25f, .25f, .75f};
    BezierPatch b;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) b.p[i][j] = vec3(vals[i], vals[j], i % 3 == 0 || j % 3 == 0 ? .5f : 0);
    return b;
}

// Newell's teapot is z-up and about 6.4 wide: turned y-up, centred and scaled to about 2.6 across.
vec3 TeapotToWorld(vec3 p) { return .4f * vec3(p.x - .2f, p.z - 1.575f, -p.y); }

class PatchSubdivision : public Demo {
public:
    bool Init() override {
        if (!renderer.Init()) return Fail("cannot build the patch shader");
        std::string file = FindAsset("patches/teapot.bpt"), error;
        if (!file.empty() && !ReadBezierPatches(file, teapot, &error)) status = error;
        for (BezierPatch &b : teapot)
            for (auto &row : b.p)
                for (vec3 &q : row) q = TeapotToWorld(q);
        Reset();
        return true;
    }
    void VariantChanged() override { Reset(); }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // Surface (depth-tested), then the control mesh and points on top.
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        renderer.Use(camera.modelview, camera.persp);
        bool subdivide = VariantIs("subdivide"), lines = VariantIs("lines"), pot = VariantIs("teapot");
        if (subdivide)
            for (int k = 0; k < 4; k++) renderer.Draw(k, subColors[k], false);
        else
            renderer.Draw(-1, pot ? teapotColor : lines ? lineColor : surfaceColor, lines);
        if (pot) return;
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.fullview, Width(), Height());
        // the control mesh: 4 x 4, or the subdivision's 7 x 7
        int n = subdivide ? 7 : 4;
        auto point = [&](int i, int j) { return subdivide ? sub49[i][j] : patch.p[i][j]; };
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                if (i < n - 1) Line(point(i, j), point(i + 1, j), 1.5f, meshColor);
                if (j < n - 1) Line(point(i, j), point(i, j + 1), 1.5f, meshColor);
            }
        DrawEvaluations();
        for (vec3 *q : ControlPoints()) {
            Disk(*q, subdivide ? 9.f : 12.f, pointColor);
            if (mover.IsSet(q)) Disk(*q, 20, pointColor, 1, true);
        }
        float size = std::clamp(Height() / 30.f, 8.f, 14.f);
        RenderText(size * .6f, size * .6f, vec3(.1f, .1f, .1f), size,
                   "dots: de Casteljau, rings: coefficients C = M B M; max difference %.1e", double(worst));
    }
    // Press on a control point grabs it; anywhere else starts a camera drag.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        vec3 *picked = down && !VariantIs("teapot") ? Pick(x, y) : nullptr;
        MoverOrCameraButton(mover, camera, picked, x, y, button, down, mods, Width(), Height());
    }
    // Drags the grabbed point (and re-fills the vertex buffer) or the camera.
    void MouseMove(float x, float y, int mods) override {
        if (MoverOrCameraMove(mover, camera, x, y, mods, Width(), Height())) SetVertices();
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'R') Reset();
        if (key == '=' || key == Key::KeypadAdd) res = std::min(64, res * 2), SetVertices();
        if (key == '-' || key == Key::KeypadSubtract) res = std::max(1, res / 2), SetVertices();
    }

private:
    Camera camera{1, 1, vec3(-55, 0, 0), vec3(0, 0, -4), 30};
    Mover mover;
    BezierPatch patch;
    std::vector<BezierPatch> teapot;
    PatchRenderer renderer;
    int res = 16;
    float worst = 0;  // the largest distance between the two evaluations, over a 9 x 9 grid

    vec3 sub49[7][7];  // the subdivide variant's 49 control points: what its mouse drags

    // The draggable control points: the patch's 16, or the 49 of the subdivision.
    std::vector<vec3 *> ControlPoints() {
        std::vector<vec3 *> points;
        if (VariantIs("subdivide"))
            for (auto &row : sub49)
                for (vec3 &q : row) points.push_back(&q);
        else
            for (auto &row : patch.p)
                for (vec3 &q : row) points.push_back(&q);
        return points;
    }
    // The patches drawn: the one patch, or the 4 sub-patches, each from its 4 x 4 of the 49 points.
    std::vector<BezierPatch> Patches() const {
        if (!VariantIs("subdivide")) return {patch};
        std::vector<BezierPatch> sub(4);
        for (int a = 0; a < 2; a++)
            for (int b = 0; b < 2; b++)
                for (int i = 0; i < 4; i++)
                    for (int j = 0; j < 4; j++) sub[a + 2 * b].p[i][j] = sub49[3 * a + i][3 * b + j];
        return sub;
    }
    // Sec. 18.6 in the picture: each patch evaluated both ways at a grid of (s, t), a dot at the de
    // Casteljau point and a ring at the coefficient point.
    void DrawEvaluations() {
        float scale = std::clamp(Height() / 400.f, .4f, 2.f);  // marks in proportion to the window
        int n = VariantIs("subdivide") ? 2 : 4;
        for (const BezierPatch &b : Patches())
            for (int i = 0; i <= n; i++)
                for (int j = 0; j <= n; j++) {
                    float s = float(i) / n, t = float(j) / n;
                    Disk(b.Point(s, t), 5 * scale, casteljauColor);
                    Disk(b.PointFromCoefficients(s, t), 11 * scale, coefficientColor, 1, true);
                }
    }
    // The control point under the mouse (the nearest if several), or nullptr.
    vec3 *Pick(float x, float y) {
        vec3 *best = nullptr;
        float bestD = 1e30f;
        for (vec3 *q : ControlPoints()) {
            float d = ScreenDSq(x, y, *q, camera.fullview, Width(), Height());
            if (MouseOver(x, y, *q, camera.fullview, Width(), Height()) && d < bestD) best = q, bestD = d;
        }
        return best;
    }
    // The initial points and view of this variant.
    void Reset() {
        mover.Unset();
        patch = DefaultPatch();
        patch.Subdivide49(sub49);
        bool pot = VariantIs("teapot");
        res = pot ? 8 : 16;
        camera = Camera(std::max(1, Width()), std::max(1, Height()), pot ? kTeapotRotation : kPatchRotation,
                        pot ? kTeapotTranslation : kPatchTranslation, 30);
        SetVertices();
    }
    // Refills the GPU buffer from the patch (or its sub-patches, or the teapot); reports how far the
    // coefficient evaluation is from de Casteljau's.
    void SetVertices() {
        std::vector<PatchRenderer::Evaluator> evaluators;
        auto add = [&evaluators](const BezierPatch &b) {
            evaluators.push_back([b](float s, float t, vec3 &p, vec3 &n) { b.Vertex(s, t, p, n); });
        };
        if (VariantIs("teapot")) {
            for (const BezierPatch &b : teapot) add(b);
            if (teapot.empty() && status.empty()) status = "assets/patches/teapot.bpt not found";
        } else {
            worst = 0;
            for (const BezierPatch &b : Patches()) {
                add(b);
                for (int i = 0; i <= 8; i++)
                    for (int j = 0; j <= 8; j++)
                        worst = std::max(worst, length(b.Point(i / 8.f, j / 8.f) -
                                                       b.PointFromCoefficients(i / 8.f, j / 8.f)));
            }
            char text[100];
            std::snprintf(text, sizeof(text), "%dx%d quads; |control points - coefficients| <= %.1e", res,
                          res, double(worst));
            status = text;
        }
        renderer.SetVertices(evaluators, res);
    }
};

ABINITIO_DEMO(PatchSubdivision,
              {.id = "bezier-patch",
               .chapter = 18,
               .section = "18.7",
               .title = "Bezier patch: 16 draggable control points, shaded quads, control mesh",
               .keys = "drag a control point: move it (in the plane facing you); drag elsewhere: rotate; "
                       "shift-drag: move; wheel: dolly; + / -: finer / coarser quads; R: reset",
               .variants = {
                   {"lines", "the quads drawn as line loops instead of shaded"},
                   {"subdivide",
                    "4 sub-patches from 49 draggable control points, one colour each (fig. 18-7)"},
                   {"teapot", "the Utah teapot: Newell's 32 patches from assets/patches/teapot.bpt"}}});

}  // namespace
