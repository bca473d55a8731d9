// ch22_animate.cpp — Principles of Animation and Exercise: Animate Geometry (book sections 22.1, 22.5)
// A ball bounces once a second while drifting side to side, its matrix a function of time:
// - slow in and slow out: its height is a parabola of time, so it slows toward the top and speeds
//   toward the floor, and the drift follows a sine, easing at each end;
// - arcs: fading dots trace where it was over the last second;
// - squash and stretch: by differential scaling, keeping its volume (x and z scale by 1/sqrt(y
//   scale)); near contact it squashes flat against the floor, in flight it stretches with its speed.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>

#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Mesh.h"
#include "abinitio/Text.h"
#include "kit/AnimateScene.h"
#include "kit/Shapes.h"
#include "kit/ViewPerspective.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const vec3 background(.55f, .68f, .82f);
using kit::animate_scene::kFloor;
constexpr float kRadius = .35f, kHeight = 1.6f;
constexpr float kContact = .1f;   // fraction of the bounce on either side of contact that squashes
constexpr float kSquash = .35f;   // the y scale loses this much at contact
constexpr float kStretch = .25f;  // the y scale gains this much at top speed

class Animation : public Demo {
public:
    bool Init() override {
        shapes::Geometry ball = shapes::Sphere(kRadius);
        shapes::Geometry floor = shapes::Box(vec3(-2.5f, kFloor - .1f, -1), vec3(2.5f, kFloor, 1));
        if (!this->ball.Set(ball.points, ball.triangles) || !this->floor.Set(floor.points, floor.triangles))
            return Fail("cannot build the ball");
        this->ball.style.color = vec3(.9f, .2f, .15f);
        this->ball.style.ambient = .4f;
        this->floor.style.color = vec3(.75f, .7f, .62f);
        this->floor.style.faceted = true;
        return true;
    }
    void Resize(int width, int height) override { persp = kit::ViewPerspective(float(width) / height); }
    void Display(double time) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        floor.Display(view, persp);
        ball.toWorld = BallMatrix(float(time));
        ball.Display(view, persp);
        // The trail keeps the depth test, so the ball hides the dots behind it.
        UseDrawShader(persp * view, Width(), Height());
        for (int i = 1; i <= 12; i++) {
            float past = float(time) - i / 12.f;
            if (past < 0) break;
            Disk(MatrixOrigin(BallMatrix(past)), 6, vec3(1, 1, 1), 1 - i / 13.f);
        }
        glDisable(GL_DEPTH_TEST);
        float size = std::clamp(float(Height()) / 24, 8.f, 16.f);
        RenderText(size * .6f, size * .6f, vec3(0, 0, 0), size,
                   Rigid() ? "rigid, linear timing" : "squash and stretch, slow in / slow out, arcs");
    }

private:
    Mesh ball, floor;
    mat4 view = kit::animate_scene::kView, persp;

    bool Rigid() const { return VariantIs("rigid"); }
    // The ball's matrix at time s: position on its arc, then the squash or stretch about its centre.
    mat4 BallMatrix(float s) const {
        float phase = s - std::floor(s);  // 0 and 1 at contact, .5 at the top
        // Height above the floor: a parabola (gravity: slow at the top), or for rigid a constant-speed
        // zigzag.
        float lift = Rigid() ? kHeight * (1 - std::fabs(1 - 2 * phase)) : kHeight * 4 * phase * (1 - phase);
        float x = 1.1f * std::sin(2 * Pi * s / 8);
        float sy = 1;
        if (!Rigid()) {
            float d =
                std::min(1.f, std::min(phase, 1 - phase) / kContact);  // 0 at contact, 1 beyond the window
            float speed = std::fabs(1 - 2 * phase);                    // 1 at contact, 0 at the top
            sy = (1 + kStretch * speed * d) * (1 - kSquash * (1 - d) * (1 - d));
        }
        float sxz = 1 / std::sqrt(sy);
        // The bottom of the ball rests on the floor when lift is 0, however squashed it is.
        vec3 centre(x, kFloor + kRadius * sy + lift, 0);
        return Translate(centre) * Scale(sxz, sy, sxz);
    }
};

ABINITIO_DEMO(Animation,
              {.id = "animate",
               .chapter = 22,
               .section = "22.5",
               .title = "Animation principles: squash and stretch, arcs, slow in and slow out",
               .variants = {{"rigid",
                             "no squash or stretch, constant-speed timing: see how lifeless it looks"}},
               .animates = true});

}  // namespace
