// ch22_keyframes.cpp — Intermediate Frames and Exercise: Animate Keyframes (book sections 22.4, 22.6)
// Four key frames of the cow, each a Frame {position, scale, orientation}, one per second in a loop.
// For time t the bracketing keys are interpolated in parts (sec 22.4): the quaternion orientation
// by slerp, scale and position linearly; the matrix is built from the parts, never by blending
// matrix elements. Grey ghosts stand at the keys, a line traces the whole path of the origin; the
// red dot is the cow's origin and the green dot a point on its z axis, showing its orientation.
// The ghosts are see-through and drawn after the moving cow, so at a key time the cow stays
// visible inside its ghost (an equal depth does not pass GL_LESS). The spline variant is the
// higher-order interpolant the exercise asks for: the position follows a closed Catmull-Rom spline
// through the keys and the orientation a Catmull-Rom spline of the keys' quaternions (slerps in place
// of lerps), so neither turns a corner at a key (sec. 21.5).
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Mesh.h"
#include "abinitio/Quaternion.h"
#include "abinitio/Text.h"
#include "abinitio/Texture.h"
#include "kit/KeyframesKeys.h"
#include "kit/ViewPerspective.h"

using namespace abinitio;

namespace {

const char *meshFile = "meshes/spot/spot_triangulated.obj";
const vec3 background(.18f, .2f, .24f);
using namespace abinitio::kit::keyframes_keys;  // kKeys, kNose, kView, KeyFrame

// Catmull-Rom point between p1 and p2 at u, with neighbours p0 and p3.
vec3 CatmullRom(vec3 p0, vec3 p1, vec3 p2, vec3 p3, float u) {
    float u2 = u * u, u3 = u2 * u;
    return .5f *
           (2 * p1 + (p2 - p0) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u2 + (3 * p1 - p0 - 3 * p2 + p3) * u3);
}

// Catmull-Rom between unit quaternions q1 and q2 at u, with neighbours q0 and q3: the Barry-Goldman
// pyramid of the position spline with each lerp replaced by a slerp (keys at times -1, 0, 1, 2).
Quaternion CatmullRom(Quaternion q0, Quaternion q1, Quaternion q2, Quaternion q3, float u) {
    Quaternion a1 = Slerp(q0, q1, u + 1), a2 = Slerp(q1, q2, u), a3 = Slerp(q2, q3, u - 1);
    Quaternion b1 = Slerp(a1, a2, (u + 1) / 2), b2 = Slerp(a2, a3, u / 2);
    return Slerp(b1, b2, u);
}

class Keyframes : public Demo {
public:
    bool Init() override {
        std::string path = FindAsset(meshFile), error;
        if (path.empty()) return Fail(std::string("cannot find asset ") + meshFile);
        if (!cow.Read(path, &error)) return Fail(error);
        return true;
    }
    void Resize(int width, int height) override { persp = kit::ViewPerspective(float(width) / height); }
    // Space pauses the playback: the picture then holds still.
    bool Animating() const override { return !paused; }
    void Display(double time) override {
        if (!paused) t = float(std::fmod(time, double(kKeys)));
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        Frame f = At(t);
        cow.toWorld = f.GetMatrix();
        cow.style.color = vec3(.85f, .75f, .55f);
        cow.Display(view, persp);
        DrawGhosts();
        cow.toWorld = f.GetMatrix();
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(persp * view, Width(), Height());
        std::vector<vec3> path;
        for (int i = 0; i <= 32 * kKeys; i++) path.push_back(At(i / 32.f).position);
        LineStrip(path, vec3(.9f, .9f, .3f), 1, 2);
        for (int i = 0; i < kKeys; i++) Disk(KeyFrame(i).position, 16, vec3(1, 1, 1), 1, true);
        vec3 nose = Vec3(cow.toWorld * vec4(kNose, 1));
        Line(f.position, nose, 2, vec3(0, .5f, 0));
        Disk(f.position, 12, vec3(1, 0, 0));
        Disk(nose, 12, vec3(0, 1, 0));
        float size = std::clamp(float(Height()) / 24, 8.f, 16.f);
        RenderText(size * .6f, size * .6f, vec3(1, 1, 1), size, "t = %.2f  %s", t,
                   Spline() ? "Catmull-Rom position and orientation" : "linear position, slerp");
    }
    void Key(int key, int) override {
        if (key == ' ') paused = !paused;
    }

private:
    Mesh cow;
    mat4 view = kView, persp;
    float t = 0;
    bool paused = false;

    bool Spline() const { return VariantIs("spline"); }
    // The keys' cows, grey and see-through (constant-alpha blending, no depth writes), over the
    // moving cow: where one coincides with it, its equal depth fails GL_LESS and the cow shows.
    void DrawGhosts() {
        glEnable(GL_BLEND);
        glBlendColor(0, 0, 0, .35f);
        glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
        glDepthMask(GL_FALSE);
        cow.style.color = vec3(.6f, .6f, .64f);
        for (int i = 0; i < kKeys; i++) {
            cow.toWorld = KeyFrame(i).GetMatrix();
            cow.Display(view, persp);
        }
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
    // The frame at time s (seconds, looping): keys i and i+1 bracket it.
    Frame At(float s) const {
        s = std::fmod(s, float(kKeys));
        int i = std::min(int(s), kKeys - 1);
        float u = s - i;
        Frame f = Interpolate(KeyFrame(i), KeyFrame((i + 1) % kKeys), u);
        if (Spline()) {
            Frame k0 = KeyFrame((i + kKeys - 1) % kKeys), k1 = KeyFrame(i), k2 = KeyFrame((i + 1) % kKeys),
                  k3 = KeyFrame((i + 2) % kKeys);
            f.position = CatmullRom(k0.position, k1.position, k2.position, k3.position, u);
            f.orientation = CatmullRom(k0.orientation, k1.orientation, k2.orientation, k3.orientation, u);
        }
        return f;
    }
};

ABINITIO_DEMO(Keyframes,
              {.id = "keyframes",
               .chapter = 22,
               .section = "22.6",
               .title = "Key frames: Frame {position, scale, orientation} interpolated (slerp + position)",
               .keys = "Space: pause",
               .variants = {{"spline",
                             "Catmull-Rom position and orientation through the keys (higher order)"}},
               .animates = true});

}  // namespace
