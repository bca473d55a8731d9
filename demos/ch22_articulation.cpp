// ch22_articulation.cpp — Articulation (book section 22.2)
// A desk lamp built as a hierarchy of Meshes: base -> lower arm -> upper arm -> shade. Each part's
// wrtParent is its joint (a translation to the end of its parent, then a rotation), and
// Mesh::SetToWorld on the base propagates child.toWorld = parent.toWorld * child.wrtParent down
// the tree, so turning a joint carries every part beyond it. Dots mark the elbow (green), the wrist
// (blue) and the shade's tip (red).
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>

#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Mesh.h"
#include "abinitio/Text.h"
#include "kit/ArticulationLamp.h"
#include "kit/Shapes.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const vec3 background(.2f, .22f, .26f);
using namespace abinitio::kit::lamp;  // the lamp's lengths, start angles, base and view

class Articulation : public Demo {
public:
    // Builds the four parts and links them into one hierarchy.
    bool Init() override {
        shapes::Geometry base = shapes::Cylinder(.55f, 0, kBaseHeight);
        shapes::Geometry lower = shapes::Box(vec3(-.07f, 0, -.07f), vec3(.07f, kLower, .07f));
        shapes::Geometry upper = shapes::Box(vec3(-.06f, 0, -.06f), vec3(.06f, kUpper, .06f));
        shapes::Geometry shade = shapes::Cylinder(.22f, 0, kShade, 20);
        if (!parts[0].Set(base.points, base.triangles) || !parts[1].Set(lower.points, lower.triangles) ||
            !parts[2].Set(upper.points, upper.triangles) || !parts[3].Set(shade.points, shade.triangles))
            return Fail("cannot build the lamp");
        const vec3 colors[] = {{.35f, .35f, .4f}, {.85f, .7f, .3f}, {.85f, .7f, .3f}, {.8f, .8f, .85f}};
        for (int i = 0; i < 4; i++) {
            parts[i].style.color = colors[i];
            parts[i].style.faceted = i == 1 || i == 2;
            if (i > 0) parts[i - 1].AddChild(&parts[i]);
        }
        Reset();
        return true;
    }
    void Resize(int width, int height) override { persp = Perspective(30, float(width) / height, .1f, 100); }
    // Only the wave variant swings its joints with time.
    bool Animating() const override { return VariantIs("wave"); }
    void Display(double time) override {
        vec3 a = angles;
        float turn = baseTurn;
        if (VariantIs("wave")) {
            float s = float(time);
            a += vec3(20 * std::sin(s), 30 * std::sin(1.3f * s + 1), 35 * std::sin(1.7f * s + 2));
            turn += 25 * std::sin(.5f * s);
        }
        Pose(a, turn);
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        for (const Mesh &m : parts) m.Display(view, persp);
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(persp * view, Width(), Height());
        Disk(Joint(2, vec3()), 12, vec3(0, 1, 0));
        Disk(Joint(3, vec3()), 12, vec3(0, 0, 1));
        Disk(Joint(3, vec3(0, kShade, 0)), 12, vec3(1, 0, 0));
        float size = std::clamp(float(Height()) / 24, 8.f, 16.f);
        RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size,
                   "shoulder %.0f  elbow %.0f  wrist %.0f  base %.0f", a.x, a.y, a.z, turn);
    }
    void Key(int key, int) override {
        if (key == 'Q') angles.x += 10;
        if (key == 'A') angles.x -= 10;
        if (key == 'W') angles.y += 10;
        if (key == 'S') angles.y -= 10;
        if (key == 'E') angles.z += 10;
        if (key == 'D') angles.z -= 10;
        if (key == 'Z') baseTurn += 10;
        if (key == 'X') baseTurn -= 10;
        if (key == 'R') Reset();
    }

private:
    Mesh parts[4];  // base, lower arm, upper arm, shade; parts[i] is the parent of parts[i + 1]
    vec3 angles;
    float baseTurn = 0;
    mat4 view = kView, persp;

    void Reset() {
        angles = kStartAngles;
        baseTurn = 0;
    }
    // Sets each joint's wrtParent, then lets the hierarchy compute every toWorld from the base's.
    void Pose(vec3 a, float turn) {
        parts[1].wrtParent = Translate(0, kBaseHeight, 0) * RotateZ(a.x);
        parts[2].wrtParent = Translate(0, kLower, 0) * RotateZ(a.y);
        parts[3].wrtParent = Translate(0, kUpper, 0) * RotateZ(a.z);
        parts[0].SetToWorld(kBasePlace * RotateY(turn));
    }
    // A point of part i, in world space.
    vec3 Joint(int i, vec3 p) const { return Vec3(parts[i].toWorld * vec4(p, 1)); }
};

ABINITIO_DEMO(Articulation,
              {.id = "articulation",
               .chapter = 22,
               .section = "22.2",
               .title = "Articulation: a lamp as a hierarchy of meshes; a parent joint carries its children",
               .keys = "Q/A shoulder, W/S elbow, E/D wrist (10 degrees each), Z/X base; R: reset",
               .variants = {{"wave", "the joints swing with time"}},
               .animates = true});

}  // namespace
