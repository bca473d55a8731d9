// ch21_euler_vs_quaternion.cpp — Comparison with Euler Angles (book section 21.4, figure 21-10)
// One pointer turns between the same two key orientations twice: on the left by interpolating its
// three Euler angles (x, then y, then z) linearly, on the right by slerping the keys' quaternions.
// The keys are Euler (0, 0, 0) and (90, 90, 90), which is one quarter turn about y; the quaternion
// pointer sweeps that quarter turn in one plane about one fixed axis, while the Euler pointer
// tumbles through a non-planar path to reach the same end. Grey ghosts mark the two keys; the
// trails follow the pointer's tip (yellow, cyan) and its fin (dimmer) over the whole interpolation.
// Time-driven: the parameter eases from 0 to 1 and back every 4 seconds (slow in, slow out), so it
// is 0.5 at 1 second.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Mesh.h"
#include "abinitio/Quaternion.h"
#include "abinitio/Text.h"
#include "kit/Shapes.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const vec3 background(.16f, .18f, .22f);
const vec3 eulerColor(.95f, .55f, .3f), quaternionColor(.35f, .6f, .95f), ghostColor(.5f, .5f, .53f);
const vec3 eulerTip(1, 0, 0), quaternionTip(0, 1, 0);  // pure marker colours at the pointers' tips
const vec3 tip(.75f, 0, 0), fin(0, .4f, 0);            // object-space points that the trails follow
const vec3 keyA(0, 0, 0), keyB(90, 90, 90);            // Euler angles, degrees
const vec3 eulerCentre(-.95f, 0, 0), quaternionCentre(.95f, 0, 0);

// Euler angles (degrees) to a rotation: x first, then y, then z.
mat4 EulerMatrix(vec3 e) { return RotateZ(e.z) * RotateY(e.y) * RotateX(e.x); }

class EulerVsQuaternion : public Demo {
public:
    // One mesh: a pointer shaft along x with a fin along y, so a roll about the shaft is visible.
    bool Init() override {
        shapes::Geometry shaft = shapes::Box(vec3(-.15f, -.08f, -.08f), vec3(.75f, .08f, .08f));
        shapes::Geometry fin = shapes::Box(vec3(-.1f, .08f, -.02f), vec3(.2f, .4f, .02f));
        int n = int(shaft.points.size());
        for (vec3 p : fin.points) shaft.points.push_back(p);
        for (int3 t : fin.triangles) shaft.triangles.push_back(int3(t.i1 + n, t.i2 + n, t.i3 + n));
        if (!pointer.Set(shaft.points, shaft.triangles)) return Fail("cannot build the pointer");
        pointer.style.faceted = true;
        qa = Quaternion(EulerMatrix(keyA));
        qb = Quaternion(EulerMatrix(keyB));
        return true;
    }
    void Resize(int width, int height) override { persp = Perspective(30, float(width) / height, .1f, 100); }
    // Space pauses the interpolation: the picture then holds still.
    bool Animating() const override { return !paused; }
    void Display(double time) override {
        if (!paused) t = float(.5 - .5 * std::cos(Pi * time / 2));
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        // The ghosts at the two keys, then the two live pointers.
        for (float key : {0.f, 1.f}) {
            pointer.style.color = ghostColor;
            Draw(EulerAt(key), eulerCentre);
            Draw(QuaternionAt(key), quaternionCentre);
        }
        pointer.style.color = eulerColor;
        Draw(EulerAt(t), eulerCentre);
        pointer.style.color = quaternionColor;
        Draw(QuaternionAt(t), quaternionCentre);
        // Trails and tip markers on top, so the paths read in full.
        glDisable(GL_DEPTH_TEST);
        mat4 fullview = persp * view;
        UseDrawShader(fullview, Width(), Height());
        Trail([](float s) { return EulerAt(s); }, eulerCentre, vec3(1, .9f, .2f));
        Trail([this](float s) { return QuaternionAt(s); }, quaternionCentre, vec3(.3f, 1, 1));
        Disk(World(EulerAt(t), eulerCentre, tip), 12, eulerTip);
        Disk(World(QuaternionAt(t), quaternionCentre, tip), 12, quaternionTip);
        float size = std::clamp(float(Height()) / 24, 8.f, 16.f);
        RenderText(eulerCentre + vec3(-.6f, .95f, 0), fullview, vec3(1, 1, 1), size, "Euler angles");
        RenderText(quaternionCentre + vec3(-.6f, .95f, 0), fullview, vec3(1, 1, 1), size, "quaternion slerp");
        RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size, "t = %.2f", t);
    }
    void Key(int key, int) override {
        if (key == ' ') paused = !paused;
        if (key == 'P' && paused) t = t >= .99f ? 0 : std::min(1.f, t + .1f);
    }

private:
    Mesh pointer;
    Quaternion qa, qb;
    mat4 view = Translate(-.2f, .15f, -7.2f) * RotateX(25) * RotateY(-20), persp;
    float t = 0;
    bool paused = false;

    // The two interpolations of the keys at parameter s.
    static mat4 EulerAt(float s) { return EulerMatrix(keyA + s * (keyB - keyA)); }
    mat4 QuaternionAt(float s) const { return Slerp(qa, qb, s).GetMatrix(); }
    // An object point p placed by rotation r about centre.
    static vec3 World(const mat4 &r, vec3 centre, vec3 p) { return centre + Vec3(r * vec4(p, 1)); }
    // Draws the pointer rotated by r about centre.
    void Draw(const mat4 &r, vec3 centre) {
        pointer.toWorld = Translate(centre) * r;
        pointer.Display(view, persp);
    }
    // The paths of the tip and the fin over the whole interpolation, with dots every eighth.
    template <typename F>
    void Trail(F at, vec3 centre, vec3 color) {
        std::vector<vec3> tips, fins;
        for (int i = 0; i <= 64; i++) {
            mat4 r = at(i / 64.f);
            tips.push_back(World(r, centre, tip));
            fins.push_back(World(r, centre, fin));
        }
        LineStrip(tips, color, 1, 2);
        LineStrip(fins, color * .6f, 1, 1.5f);
        for (int i = 0; i <= 64; i += 8) Disk(tips[i], 6, color * .8f);
    }
};

ABINITIO_DEMO(EulerVsQuaternion,
              {.id = "euler-vs-quaternion",
               .chapter = 21,
               .section = "21.4",
               .title = "Euler-angle vs quaternion interpolation: the wobble vs the planar sweep",
               .keys = "Space: pause; P: step the parameter by 0.1 while paused",
               .animates = true});

}  // namespace
