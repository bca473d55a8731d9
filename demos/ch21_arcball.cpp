// ch21_arcball.cpp — The Quaternion Arcball (book sections 21.6-21.7)
// The cow is turned by an arcball: the mouse moves on a virtual sphere whose outline is the circle
// drawn about the window's centre. A drag rotates by the quaternion that carries the sphere vector
// under the mouse-down point to the one under the mouse now (axis = their cross product, angle =
// the angle between them); the arc between the two vectors is drawn on the sphere, its end points
// marked, and the corner reads the drag's angle and axis. The cow's own x, y, z axes (red, green,
// blue) show its orientation. A drag outside the circle slides on the rim: a roll about the view z.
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
#include "kit/ArcballArc.h"
#include "kit/ArcballScene.h"
#include "kit/ViewPerspective.h"

using namespace abinitio;
using namespace abinitio::kit;
using namespace abinitio::kit::arcball_scene;  // view, start, axis length, ball size

namespace {

const char *meshFile = "meshes/spot/spot_triangulated.obj";
const vec3 background(.18f, .2f, .24f);
const vec3 cowColor(.8f, .72f, .55f);      // tan: far from the pure axis colours
const vec3 circleColor(.85f, .85f, .85f);  // the arcball's outline

class ArcballRotation : public Demo {
public:
    // Reads the cow; its starting orientation is a three-quarter view.
    bool Init() override {
        std::string path = FindAsset(meshFile), error;
        if (path.empty()) return Fail(std::string("cannot find asset ") + meshFile);
        if (!cow.Read(path, &error)) return Fail(error);
        cow.style.color = cowColor;
        Reset();
        return true;
    }
    // The ball stays centred on the window, its radius a fixed fraction of the smaller side.
    void Resize(int width, int height) override {
        arcball.SetCenter(vec2(width / 2.f, height / 2.f), kBallFraction * std::min(width, height));
        persp = kit::ViewPerspective(float(width) / height);
    }
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        cow.Display(view, persp);
        // The overlays are drawn on top: they explain the rotation and must not hide behind the cow.
        glDisable(GL_DEPTH_TEST);
        DrawAxes();
        DrawBall();
    }
    void MouseButton(float x, float y, int button, bool down, int) override {
        if (button != MouseLeft) return;
        if (down)
            arcball.Down(x, y, cow.toWorld);
        else
            arcball.Up();
    }
    void MouseMove(float x, float y, int) override {
        if (!arcball.Dragging()) return;
        cow.toWorld = arcball.Drag(x, y);
    }
    void Key(int key, int) override {
        if (key == 'R') Reset();
    }

private:
    Mesh cow;
    Arcball arcball;
    mat4 view = kView, persp;

    // The starting orientation: a three-quarter view of the cow from slightly above.
    void Reset() { cow.toWorld = kStart; }

    // The cow's x, y and z axes as lines with a pure-coloured dot at each tip.
    void DrawAxes() {
        mat4 fullview = persp * view;
        UseDrawShader(fullview, Width(), Height());
        vec3 origin = Vec3(cow.toWorld * vec4(0, 0, 0, 1));
        const vec3 colors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (int i = 0; i < 3; i++) {
            vec4 axis(0, 0, 0, 1);
            axis[i] = kAxisLength;
            vec3 tip = Vec3(cow.toWorld * axis);
            // The line is a darker shade so only the dot has the pure colour.
            Line(origin, tip, 2, colors[i] * .6f);
            Disk(tip, 12, colors[i]);
        }
    }

    // The ball's outline, and during a drag the arc on the sphere from the down vector to the current one.
    void DrawBall() {
        UseDrawShader(ScreenMode(), Width(), Height());
        vec2 c = arcball.center;
        float r = arcball.radius;
        std::vector<vec2> circle;
        for (int i = 0; i <= 96; i++) {
            float a = 2 * Pi * i / 96;
            circle.push_back(c + r * vec2(std::cos(a), std::sin(a)));
        }
        LineStrip(circle, circleColor, 1, 2);
        float size = std::clamp(float(Height()) / 24, 8.f, 16.f);
        if (!arcball.Dragging()) {
            RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size, "drag to rotate");
            return;
        }
        // The arc between the arcball's mouse-down and current sphere vectors (kit/ArcballArc.h).
        DrawArcballArc(arcball, Width(), Height());
        // The drag's quaternion as an angle and an axis (in view coordinates).
        Quaternion q = arcball.GetQ();
        float angle = 2 * std::acos(std::clamp(q.w, -1.f, 1.f));
        vec3 axis(q.x, q.y, q.z);
        if (length(axis) > 1e-6f) axis = normalize(axis);
        RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size, "angle %.1f  axis (%.2f, %.2f, %.2f)",
                   Degrees(angle), axis.x, axis.y, axis.z);
    }
};

ABINITIO_DEMO(ArcballRotation,
              {.id = "arcball",
               .chapter = 21,
               .section = "21.6",
               .title = "The quaternion arcball: the virtual sphere, the drag arc, the rotation",
               .keys = "drag: rotate (outside the circle: roll); R: reset"});

}  // namespace
