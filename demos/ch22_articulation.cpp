// ch22_articulation.cpp — Articulation (book section 22.2)
// A desk lamp of four Meshes linked as a hierarchy: base -> lower arm -> upper arm -> shade; each
// part's origin is its joint. Articulated interactively, the book's way: a click picks the part
// under the mouse and centres an Arcball on its joint. A drag that starts on the joint (the white
// ring) moves the part with the Mover, its descendants translated with it (TranslateTransform); a
// drag anywhere else in the circle turns the part about its joint with the Arcball, its descendants
// turned and carried round the joint (RotateTransform). Both work from the Frame {position, scale,
// orientation} of every part stored at mouse-down, and need no matrix relating a part to its
// parent. Dots mark the elbow (green), the wrist (blue) and the shade's tip (red).
// Differs from the book: the Arcball's view-axes rotation is turned into world axes under this tilted view.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <vector>

#include "abinitio/Arcball.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Mesh.h"
#include "abinitio/Quaternion.h"
#include "abinitio/SceneFile.h"
#include "abinitio/Text.h"
#include "abinitio/Widgets.h"
#include "kit/ArcballArc.h"
#include "kit/ArticulationLamp.h"
#include "kit/Shapes.h"
#include "kit/ViewPerspective.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const vec3 background(.2f, .22f, .26f);
using namespace abinitio::kit::lamp;  // the lamp's lengths, start angles, base and view
constexpr int kParts = 4;
const char *partNames[kParts] = {"base", "lower arm", "upper arm", "shade"};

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
        for (int i = 0; i < kParts; i++) {
            parts[i].style.color = colors[i];
            parts[i].style.faceted = i == 1 || i == 2;
            if (i > 0) parts[i - 1].AddChild(&parts[i]);
        }
        Reset();
        return true;
    }
    void Resize(int width, int height) override { persp = kit::ViewPerspective(float(width) / height); }
    // Only the wave variant swings its joints with time.
    bool Animating() const override { return VariantIs("wave"); }
    void Display(double time) override {
        if (VariantIs("wave")) {
            float s = float(time);
            vec3 a = kStartAngles +
                     vec3(20 * std::sin(s), 30 * std::sin(1.3f * s + 1), 35 * std::sin(1.7f * s + 2));
            Pose(a, 25 * std::sin(.5f * s));
        }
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
        if (picked >= 0) {
            DrawWidgets();
            const char *mode = mover.IsDragging() ? "moving" : arcball.Dragging() ? "rotating" : "picked";
            RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size, "%s: %s", partNames[picked], mode);
        } else
            RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size,
                       VariantIs("wave") ? "joints swing with time" : "click a part of the lamp");
    }
    // The book's Down: pick a part (or keep the picked one when its joint or circle is hit), decide
    // Mover or Arcball, and store every part's frame.
    void MouseButton(float x, float y, int button, bool down, int) override {
        if (button != MouseLeft || VariantIs("wave")) return;
        if (!down) {
            mover.Up();
            arcball.Up();
            return;
        }
        if (picked >= 0) PlaceArcball();
        int hit = PickPart(x, y);
        bool onJoint = picked >= 0 && arcball.MouseOverCenter(x, y);
        bool inCircle = picked >= 0 && arcball.MouseInSphere(x, y);
        if (!onJoint && (hit >= 0 || !inCircle)) picked = hit;
        if (picked < 0) return;
        PlaceArcball();
        bool moverPicked = arcball.MouseOverCenter(x, y);
        StoreFrames();
        if (moverPicked) {
            moverPoint = frameDown[picked].position;
            mover.Down(&moverPoint, x, y, view, persp, Width(), Height());
        } else
            arcball.Down(x, y);
    }
    // The book's Drag: the Mover's translation or the Arcball's rotation, each the change since Down.
    void MouseMove(float x, float y, int) override {
        if (picked < 0) return;
        if (mover.IsDragging()) {
            mover.Drag(x, y, view, persp, Width(), Height());
            TranslateTransform(picked, moverPoint - frameDown[picked].position);
        }
        if (arcball.Dragging()) {
            Quaternion qRot = arcball.Drag(x, y);
            RotateTransform(picked, ViewToWorld(qRot), nullptr);
        }
    }
    // Keys turn a joint about its own axis (z for the arms, y for the base) with the same RotateTransform.
    void Key(int key, int) override {
        const struct {
            int key, part;
            float degrees;
        } turns[] = {{'Q', 1, 10}, {'A', 1, -10}, {'W', 2, 10}, {'S', 2, -10},
                     {'E', 3, 10}, {'D', 3, -10}, {'Z', 0, 10}, {'X', 0, -10}};
        for (const auto &t : turns)
            if (key == t.key && !VariantIs("wave")) {
                StoreFrames();
                vec4 local = t.part == 0 ? vec4(0, 1, 0, 0) : vec4(0, 0, 1, 0);
                vec3 axis = Vec3(parts[t.part].toWorld * local);
                RotateTransform(t.part, Quaternion(axis, Radians(t.degrees)), nullptr);
            }
        if (key == 'R') Reset();
    }

private:
    Mesh parts[kParts];       // base, lower arm, upper arm, shade; parts[i] is the parent of parts[i + 1]
    Frame frameDown[kParts];  // every part's frame at mouse-down (sec. 22.2)
    Mover mover;
    Arcball arcball;
    vec3 moverPoint;  // the picked part's origin as the Mover drags it
    int picked = -1;
    mat4 view = kView, persp;

    // The start pose, from joint angles.
    void Reset() {
        Pose(kStartAngles, 0);
        picked = -1;
        mover.Unset();
    }
    // Forward kinematics from joint angles (the start pose and the wave variant): each joint's
    // wrtParent, then the hierarchy computes every toWorld from the base's.
    void Pose(vec3 a, float turn) {
        parts[1].wrtParent = Translate(0, kBaseHeight, 0) * RotateZ(a.x);
        parts[2].wrtParent = Translate(0, kLower, 0) * RotateZ(a.y);
        parts[3].wrtParent = Translate(0, kUpper, 0) * RotateZ(a.z);
        parts[0].SetToWorld(kBasePlace * RotateY(turn));
    }
    // A point of part i, in world space.
    vec3 Joint(int i, vec3 p) const { return Vec3(parts[i].toWorld * vec4(p, 1)); }
    int Index(const Mesh *m) const { return int(m - parts); }
    // The book's store of frames at mouse-down: origin, scale and orientation of every part.
    void StoreFrames() {
        for (int i = 0; i < kParts; i++) {
            const mat4 &t = parts[i].toWorld;
            frameDown[i] = Frame(MatrixOrigin(t), MatrixScale(t), Quaternion(t));
        }
    }
    // The book's TranslateTransform: part i and its descendants at their mouse-down origins plus pDif.
    void TranslateTransform(int i, vec3 pDif) {
        SetMatrixOrigin(parts[i].toWorld, frameDown[i].position + pDif);
        for (Mesh *child : parts[i].children) TranslateTransform(Index(child), pDif);
    }
    // The book's RotateTransform: part i's mouse-down orientation turned by qRot; a descendant's
    // origin is also turned about center (the picked part's origin), so it rides round the joint.
    void RotateTransform(int i, const Quaternion &qRot, const vec3 *center) {
        const Frame &f = frameDown[i];
        mat4 &t = parts[i].toWorld;
        (qRot * f.orientation).SetMatrix(t, f.scale);
        if (center) {
            mat4 x = Translate(*center) * qRot.GetMatrix() * Translate(-*center);
            SetMatrixOrigin(t, Vec3(x * vec4(f.position, 1)));
        }
        const vec3 *c = center ? center : &f.position;
        for (Mesh *child : parts[i].children) RotateTransform(Index(child), qRot, c);
    }
    // A rotation in view (screen) axes as the same turn in world axes: view^-1 * q * view.
    Quaternion ViewToWorld(const Quaternion &q) const {
        Quaternion v = Quaternion(mat3(view));
        return v.Conjugate() * q * v;
    }
    // The part whose triangles the ray through (x, y) hits first; -1 for none.
    int PickPart(float x, float y) const {
        vec3 origin, dir;
        ScreenRay(x, y, view, persp, Width(), Height(), origin, dir);
        int best = -1;
        float bestD = 0;
        for (int i = 0; i < kParts; i++) {
            float d = RayMeshDistance(origin, dir, parts[i].points, parts[i].triangles, parts[i].toWorld);
            if (d >= 0 && (best < 0 || d < bestD)) best = i, bestD = d;
        }
        return best;
    }
    // Centres the Arcball on the picked part's joint, its circle just enclosing the part on screen.
    void PlaceArcball() {
        mat4 fullview = persp * view;
        vec2 c = ScreenPoint(MatrixOrigin(parts[picked].toWorld), fullview, Width(), Height());
        float r = 30;
        for (vec3 p : parts[picked].points)
            r = std::max(r, 1.15f * length(ScreenPoint(Joint(picked, p), fullview, Width(), Height()) - c));
        arcball.SetCenter(c, r);
    }
    // The picked part's Arcball circle, its joint ring (the Mover's spot) and the drag's arc.
    void DrawWidgets() {
        if (!arcball.Dragging() && !mover.IsDragging()) PlaceArcball();
        UseDrawShader(ScreenMode(), Width(), Height());
        std::vector<vec2> circle;
        for (int i = 0; i <= 72; i++)
            circle.push_back(arcball.center +
                             arcball.radius * vec2(std::cos(2 * Pi * i / 72), std::sin(2 * Pi * i / 72)));
        LineStrip(circle, vec3(.85f, .85f, .85f), 1, 2);
        vec2 joint = ScreenPoint(MatrixOrigin(parts[picked].toWorld), persp * view, Width(), Height());
        Disk(joint, 22, vec3(1, 1, 1), 1, true);
        DrawArcballArc(arcball, Width(), Height());
    }
};

ABINITIO_DEMO(
    Articulation,
    {.id = "articulation",
     .chapter = 22,
     .section = "22.2",
     .title = "Articulation: pick a part of the lamp; Arcball turns it about its joint, Mover moves it; "
              "children follow",
     .keys = "drag a part: rotate about its joint; drag its joint ring: move it (children follow); "
             "Q/A shoulder, W/S elbow, E/D wrist, Z/X base; R: reset",
     .variants = {{"wave", "the joints swing with time"}},
     .animates = true});

}  // namespace
