// ch21_euler_vs_quaternion.cpp — Comparison with Euler Angles (book section 21.4, figures 21-1, 21-10)
// The book's two reference frames: XYZ, and the frame turned 90 degrees about z and then 90 about y
// (X goes to y, Y to z, Z to x). Each frame is drawn as unit-length axes (red, green, blue; the
// first key's wide, the second's narrow over them); the frames in between, at every sixth of the
// way, are half size. The top row interpolates the two
// Euler angles linearly (figure 21-1): the axes' tips sweep non-planar paths, the axis wobbles. The
// bottom row slerps the frames' quaternions (figure 21-10): the tips sweep one circle about one
// fixed axis. Left: an oblique view; right: the side view, edge-on to that circle, where the
// quaternion's sweeps are one straight line and the Euler sweeps bow off it. White dots ride the
// tips at the time-driven parameter, which eases from 0 to 1 and back every 4 seconds (0.5 at 1 s).
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Quaternion.h"
#include "abinitio/Text.h"
#include "kit/EulerVsQuaternionScene.h"

using namespace abinitio;

namespace {

const vec3 background(.16f, .18f, .22f);
const vec3 axisColors[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
constexpr int kSteps = 6;  // in-between frames at every 1/kSteps of the way
// The fixed axis, the oblique and side views, and the linear Euler angles (EulerAt).
using namespace abinitio::kit::euler_vs_quaternion_scene;

class EulerVsQuaternion : public Demo {
public:
    bool Init() override {
        qb = Quaternion(EulerAt(1));
        return true;
    }
    void Resize(int width, int height) override { persp = kit::ViewPerspective(float(width) / height); }
    // Space pauses the interpolation: the picture then holds still.
    bool Animating() const override { return !paused; }
    void Display(double time) override {
        if (!paused) t = float(.5 - .5 * std::cos(Pi * time / 2));
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        int w = Width() / 2, h = Height() / 2;
        for (int row = 0; row < 2; row++)
            for (int column = 0; column < 2; column++) {
                glViewport(column * w, (1 - row) * h, w, h);
                Panel(row == 0, persp * (column == 0 ? kOblique : kSide), w, h);
            }
        glViewport(0, 0, Width(), Height());
        UseDrawShader(ScreenMode(), Width(), Height());
        Line(vec2(0, float(h)), vec2(float(Width()), float(h)), 1, vec3(.4f, .42f, .46f));
        Line(vec2(float(w), 0), vec2(float(w), float(Height())), 1, vec3(.4f, .42f, .46f));
        float size = std::clamp(float(Height()) / 32, 8.f, 16.f), x = size * .5f;
        RenderText(x, Height() - 1.3f * size, vec3(1, 1, 1), size, "Euler angles: oblique");
        RenderText(w + x, Height() - 1.3f * size, vec3(1, 1, 1), size, "Euler angles: side");
        RenderText(x, h - 1.3f * size, vec3(1, 1, 1), size, "quaternion slerp: oblique");
        RenderText(w + x, h - 1.3f * size, vec3(1, 1, 1), size, "quaternion slerp: side");
        RenderText(x, .5f * size, vec3(1, 1, 1), size, "t = %.2f", t);
    }
    void Key(int key, int) override {
        if (key == ' ') paused = !paused;
        if (key == 'P' && paused) t = t >= .99f ? 0 : std::min(1.f, t + .1f);
    }

private:
    Quaternion qa, qb;
    mat4 persp;
    float t = 0;
    bool paused = false;

    mat4 At(bool euler, float s) const { return euler ? EulerAt(s) : Slerp(qa, qb, s).GetMatrix(); }
    // One panel in the current viewport (w x h): the keys, the in-between frames, the tips' sweeps.
    void Panel(bool euler, const mat4 &fullview, int w, int h) {
        UseDrawShader(fullview, w, h);
        for (int i = 0; i < 3; i++) {
            std::vector<vec3> sweep;
            for (int k = 0; k <= 60; k++) sweep.push_back(Vec3(At(euler, k / 60.f) * vec4(axes[i], 0)));
            LineStrip(sweep, axisColors[i] * .7f + vec3(.3f), 1, 2);
        }
        for (int k = 1; k < kSteps; k++) Triad(At(euler, float(k) / kSteps), .5f, 1.5f);
        // the second key's axes lie along the first's (X goes to y, ...): wide under narrow, both show
        Triad(At(euler, 0), 1, 6);
        Triad(At(euler, 1), 1, 2.5f);
        for (vec3 a : axes) Disk(Vec3(At(euler, t) * vec4(a, 0)), 10, vec3(1, 1, 1));
    }
    // A frame's axes from the origin, length long, in red, green and blue.
    static void Triad(const mat4 &frame, float length, float width) {
        for (int i = 0; i < 3; i++)
            Line(vec3(), length * Vec3(frame * vec4(axes[i], 0)), width, axisColors[i]);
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
