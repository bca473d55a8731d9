// ch18_coons_patch.cpp — The Coons patch (book section 18.1)
// A Coons patch from four connected cubic Bézier boundary curves (blue), 12 control points in all
// (red disks; the 4 corners shared by two curves), which the mouse drags with the Mover. The surface,
// shaded, is the sum of the two ruled surfaces between opposite boundaries minus the bilinear surface
// of the corners, so it interpolates all four curves; unlike a Bézier patch it has no interior control
// points. Its quads are written to the vertex buffer through glMapBuffer whenever a point moves.
// Differs from the book: no GL_QUADS in the core profile, so each quadrilateral is two triangles.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <vector>

#include "abinitio/BezierPatch.h"
#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Widgets.h"
#include "kit/CoonsPatchScene.h"
#include "kit/PatchRenderer.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const vec3 background(.95f, .95f, .93f), polygonColor(.45f, .45f, .45f), pointColor(.85f, .1f, .1f),
    curveColor(.05f, .35f, .85f), surfaceColor(.9f, .7f, .2f);

// The boundary ring (corners on a square, each boundary a different S or arch) and the view.
using namespace abinitio::kit::coons_patch_scene;

class CoonsSurface : public Demo {
public:
    bool Init() override {
        if (!renderer.Init()) return Fail("cannot build the patch shader");
        Reset();
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // The surface (depth-tested), then the boundary curves, control polygons and points on top.
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        renderer.Use(camera.modelview, camera.persp);
        renderer.Draw(-1, surfaceColor, false);
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.fullview, Width(), Height());
        CoonsPatch coons = CoonsPatch::FromRing(ring);
        std::vector<vec3> points;
        for (const Bezier &c : coons.c) {
            for (int i = 0; i < 3; i++) Line(c.p[i], c.p[i + 1], 1, polygonColor);
            c.Polyline(60, points);
            LineStrip(points, curveColor, 1, 3);
        }
        for (vec3 &q : ring) {
            Disk(q, 12, pointColor);
            if (mover.IsSet(&q)) Disk(q, 20, pointColor, 1, true);
        }
    }
    // Press on a control point grabs it; anywhere else starts a camera drag.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        vec3 *picked = down ? Pick(x, y) : nullptr;
        MoverOrCameraButton(mover, camera, picked, x, y, button, down, mods, Width(), Height());
    }
    // Drags the grabbed point (a corner moves both its curves: they share it) or the camera.
    void MouseMove(float x, float y, int mods) override {
        if (MoverOrCameraMove(mover, camera, x, y, mods, Width(), Height())) SetVertices();
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'R') Reset();
    }

private:
    Camera camera = StartCamera();
    Mover mover;
    vec3 ring[12];
    PatchRenderer renderer;
    const int res = 24;

    // The control point under the mouse (the nearest if several), or nullptr.
    vec3 *Pick(float x, float y) {
        vec3 *best = nullptr;
        float bestD = 1e30f;
        for (vec3 &q : ring) {
            float d = ScreenDSq(x, y, q, camera.fullview, Width(), Height());
            if (MouseOver(x, y, q, camera.fullview, Width(), Height()) && d < bestD) best = &q, bestD = d;
        }
        return best;
    }
    void Reset() {
        mover.Unset();
        std::copy(kRing, kRing + 12, ring);
        camera = StartCamera(Width(), Height());
        SetVertices();
    }
    // Refills the GPU buffer from the patch the ring now defines.
    void SetVertices() {
        CoonsPatch coons = CoonsPatch::FromRing(ring);
        renderer.SetVertices({[coons](float s, float t, vec3 &p, vec3 &n) { coons.Vertex(s, t, p, n); }},
                             res);
    }
};

ABINITIO_DEMO(CoonsSurface,
              {.id = "coons-patch",
               .chapter = 18,
               .section = "18.1",
               .title = "Coons patch: a surface from four draggable boundary curves",
               .keys = "drag a control point: move it (in the plane facing you); drag elsewhere: rotate; "
                       "shift-drag: move; wheel: dolly; R: reset"});

}  // namespace
