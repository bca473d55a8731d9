// ch21_arcball_meshes.cpp — Exercise: an Arcball for Multiple Meshes (book section 21.8)
// Three meshes (the cow, a box and a ball) each keep their own transform. A click picks the mesh
// whose on-screen ball (the circle drawn about the selected one) contains the mouse, nearest centre
// first. A drag that starts on the mesh's centre dot moves it with the Mover (sec 11.2: in the plane
// through it facing the viewer); a drag anywhere else inside its circle turns it with an Arcball
// centred on its projected origin, so it spins about its own centre and the others stay put; while
// the button is down the drag's arc is drawn on that mesh's ball, as in `arcball` (sec. 21.7).
// A click on empty space clears the selection.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "abinitio/Arcball.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Mesh.h"
#include "abinitio/Text.h"
#include "abinitio/Texture.h"
#include "abinitio/Widgets.h"
#include "kit/ArcballArc.h"
#include "kit/ArcballMeshesScene.h"
#include "kit/Shapes.h"
#include "kit/ViewPerspective.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const char *meshFile = "meshes/spot/spot_triangulated.obj";
const vec3 background(.18f, .2f, .24f);
using namespace abinitio::kit::arcball_meshes_scene;  // view, starts, ball radius
const char *names[kCount] = {"cow", "box", "ball"};
const vec3 colors[kCount] = {{.8f, .72f, .55f}, {.55f, .75f, .55f}, {.6f, .6f, .85f}};
const vec3 dotColors[kCount] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // pure: the centre dots
constexpr float kScale = .45f;  // each mesh fits in +/-1 and is drawn at this scale
constexpr float kDotSize = 12;  // pixels
constexpr float kDotPick = 9;   // pixels from the centre that grab the Mover

class ArcballMeshes : public Demo {
public:
    // The cow from its file; the box and the ball generated.
    bool Init() override {
        std::string path = FindAsset(meshFile), error;
        if (path.empty()) return Fail(std::string("cannot find asset ") + meshFile);
        if (!meshes[0].Read(path, &error)) return Fail(error);
        shapes::Geometry box = shapes::Box(vec3(-.8f, -.6f, -.5f), vec3(.8f, .6f, .5f));
        shapes::Geometry ball = shapes::Sphere(.9f);
        if (!meshes[1].Set(box.points, box.triangles) || !meshes[2].Set(ball.points, ball.triangles))
            return Fail("cannot build the shapes");
        meshes[1].style.faceted = true;
        for (int i = 0; i < kCount; i++) meshes[i].style.color = colors[i];
        Reset();
        return true;
    }
    void Resize(int width, int height) override { persp = kit::ViewPerspective(float(width) / height); }
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        for (Mesh &m : meshes) m.Display(view, persp);
        glDisable(GL_DEPTH_TEST);
        mat4 fullview = persp * view;
        UseDrawShader(fullview, Width(), Height());
        for (int i = 0; i < kCount; i++) Disk(Origin(i), kDotSize, dotColors[i]);
        UseDrawShader(ScreenMode(), Width(), Height());
        float size = std::clamp(float(Height()) / 24, 8.f, 16.f);
        if (selected >= 0) {
            vec2 c = ScreenPoint(Origin(selected), fullview, Width(), Height());
            float r = BallRadius(selected);
            std::vector<vec2> circle;
            for (int i = 0; i <= 72; i++)
                circle.push_back(c + r * vec2(std::cos(2 * Pi * i / 72), std::sin(2 * Pi * i / 72)));
            LineStrip(circle, vec3(.85f, .85f, .85f), 1, 2);
            // The arcball is centred on this mesh's origin while it turns it: the arc lies on this ball.
            DrawArcballArc(arcball, Width(), Height());
            RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size, "selected: %s (%s)", names[selected],
                       mover.IsDragging()   ? "moving"
                       : arcball.Dragging() ? "rotating"
                                            : "idle");
        } else
            RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size, "click a mesh");
    }
    // Picks the mesh under the mouse, then grabs its origin (on the dot) or starts its arcball.
    void MouseButton(float x, float y, int button, bool down, int) override {
        if (button != MouseLeft) return;
        if (!down) {
            mover.Up();
            arcball.Up();
            return;
        }
        selected = Pick(x, y);
        if (selected < 0) {
            mover.Unset();
            return;
        }
        Mesh &m = meshes[selected];
        vec2 c = ScreenPoint(Origin(selected), persp * view, Width(), Height());
        if (length(vec2(x, y) - c) <= kDotPick)
            mover.Down(&m.toWorld, x, y, view, persp, Width(), Height());
        else {
            mover.Unset();
            arcball.SetCenter(c, BallRadius(selected));
            arcball.Down(x, y, m.toWorld);
        }
    }
    void MouseMove(float x, float y, int) override {
        if (selected < 0) return;
        if (mover.IsDragging()) mover.Drag(x, y, view, persp, Width(), Height());
        // The drag's rotation is in view space, which here is world space turned by nothing: the
        // view only translates, so the mesh turns the way the mouse moves.
        if (arcball.Dragging()) meshes[selected].toWorld = arcball.Drag(x, y);
    }
    void MouseWheel(float spin, int) override {
        if (selected >= 0) {
            mover.Down(&meshes[selected].toWorld, 0, 0, view, persp, Width(), Height());
            mover.Up();
            mover.Wheel(spin, view);
        }
    }
    void Key(int key, int) override {
        if (key == 'R') Reset();
    }

private:
    Mesh meshes[kCount];
    Mover mover;
    Arcball arcball;
    int selected = -1;
    mat4 view = kView, persp;

    // Each mesh at its start, a little turned so it looks solid.
    void Reset() {
        for (int i = 0; i < kCount; i++)
            meshes[i].toWorld =
                Translate(kStarts[i]) * RotateX(20) * RotateY(i == 0 ? 145.f : 30.f) * Scale(kScale);
        selected = -1;
        mover.Unset();
    }
    vec3 Origin(int i) const { return MatrixOrigin(meshes[i].toWorld); }
    // The mesh's arcball radius in pixels: its world ball projected at its depth.
    float BallRadius(int i) const {
        mat4 fullview = persp * view;
        vec3 o = Origin(i);
        return length(ScreenPoint(o + vec3(kBallWorld, 0, 0), fullview, Width(), Height()) -
                      ScreenPoint(o, fullview, Width(), Height()));
    }
    // The mesh whose circle holds (x, y), nearest centre first; -1 for none.
    int Pick(float x, float y) const {
        int best = -1;
        float bestD = 0;
        for (int i = 0; i < kCount; i++) {
            float d = length(vec2(x, y) - ScreenPoint(Origin(i), persp * view, Width(), Height()));
            if (d <= BallRadius(i) && (best < 0 || d < bestD)) best = i, bestD = d;
        }
        return best;
    }
};

ABINITIO_DEMO(ArcballMeshes,
              {.id = "arcball-meshes",
               .chapter = 21,
               .section = "21.8",
               .title = "Exercise: an arcball for multiple meshes (Mover to place, Arcball to orient)",
               .keys = "click: select; drag a centre dot: move; drag inside the circle: rotate; "
                       "wheel: move the selected mesh in depth; R: reset"});

}  // namespace
