// Camera.cpp: sec. 8.2's camera: arcball rotation kept level, pan, dolly, roll and perspective.
#include "abinitio/Camera.h"

#include <algorithm>
#include <cmath>

namespace abinitio {

namespace {

// The roll (radians, |roll| <= 90 degrees) that makes RotateZ(roll)*r level: the camera's x axis, seen in
// world space (row 0 of r), gets zero y. Sec. 8.2 derives the same angle with acos and a sign test; atan2
// of row 0's y against row 1's y is equivalent and has no clamping to do. Taking the smaller of the two
// solutions keeps "up" in the same hemisphere, so dragging over the pole never flips the view.
float LevelingRoll(const mat4 &r) {
    float a = r[0][1], b = r[1][1];
    // Looking straight up or down: the horizon is undefined, so no correction (as the book notes).
    if (a * a + b * b < 1e-10f) return 0;
    float roll = std::atan2(a, b);
    if (roll > Pi / 2) roll -= Pi;
    if (roll < -Pi / 2) roll += Pi;
    return roll;
}

// r with its horizon tilted by exactly tiltDeg (0: level).
mat4 Level(const mat4 &r, float tiltDeg) {
    mat4 untilted = RotateZ(-tiltDeg) * r;
    return RotateZ(tiltDeg) * RotateZ(Degrees(LevelingRoll(untilted))) * untilted;
}

// The upper 3x3 of m with its rows normalized: m's rotation without its scale or translation.
mat4 PureRotation(const mat4 &m) {
    mat4 r;
    for (int i = 0; i < 3; i++) {
        vec3 row = normalize(vec3(m[i][0], m[i][1], m[i][2]));
        r[i] = vec4(row, 0);
    }
    return r;
}

}  // namespace

// Sets the view from Euler angles and a translation, and sizes projection and arcball to the framebuffer.
Camera::Camera(int scrnW, int scrnH, vec3 rotDeg, vec3 t, float fov, float nearDist, float farDist,
               bool invertVertical)
    : fov(fov), nearDist(nearDist), farDist(farDist), invertVertical(invertVertical) {
    width = scrnW;
    height = scrnH;
    // Rotate about x first, then y, then z (the z part is a roll, which later drags keep).
    SetModelview(Translate(t) * RotateZ(rotDeg.z) * RotateY(rotDeg.y) * RotateX(rotDeg.x));
    Resize(scrnW, scrnH);
}

// Radius margin: 50 pixels, but never more than a tenth of the smaller side.
float Camera::ArcballMargin(int w, int h) { return std::min(50.f, std::min(w, h) / 10.f); }

// New framebuffer: aspect ratio and arcball placement, the same rule as at construction.
void Camera::Resize(int scrnW, int scrnH) {
    width = scrnW;
    height = scrnH;
    float half = std::min(scrnW, scrnH) / 2.f;
    arcball.SetCenter(vec2(scrnW / 2.f, scrnH / 2.f), std::max(1.f, half - ArcballMargin(scrnW, scrnH)));
    Update();
}

// Plain or shift button press.
void Camera::MouseDown(float x, float y, bool shift, bool control) { MouseDown(x, y, shift, control, false); }

// Any button press: the right button and shift translate, otherwise the arcball rotates.
void Camera::MouseDown(float x, float y, bool shift, bool /*control*/, bool rightButton) {
    down = true;
    translating = shift || rightButton;
    Anchor(Mouse(x, y));
}

// Restarts the drag at m, so a change of mode mid-drag does not make the view jump.
void Camera::Anchor(vec2 m) {
    mouseDown = m;
    tranDown = tran;
    arcball.Down(m.x, m.y, rot);
}

// Follows the mouse: translate by tranSpeed per pixel, or rotate by the arcball and re-level.
void Camera::MouseDrag(float x, float y, bool shift) {
    if (!down) return;
    vec2 m = Mouse(x, y);
    // Pressing shift during a rotating drag turns it into a translating one for the rest of the drag.
    if (shift && !translating) {
        translating = true;
        Anchor(m);
    }
    if (translating) {
        vec2 d = (m - mouseDown) * tranSpeed;
        tran = tranDown + vec3(d.x, d.y, 0);
    } else
        rot = Level(PureRotation(arcball.Drag(m.x, m.y)), roll);
    Update();
}

// Button released.
void Camera::MouseUp() {
    down = false;
    translating = false;
    arcball.Up();
}

// Wheel: dolly along the view's z, or (shift) roll about it through the rotate centre.
void Camera::MouseWheel(float spin, bool shift) {
    if (shift) {
        roll += spin * rollSpeed;
        rot = RotateZ(spin * rollSpeed) * rot;
    } else
        tran.z += spin * wheelSpeed;
    Update();
}

// Moves the pivot and compensates tran so that modelview stays the same.
void Camera::SetRotateCenter(vec3 p) {
    // modelview = Translate(tran + rc - rot*rc) * rot; keep its translation constant.
    vec3 oldOffset = rotateCenter - Vec3(rot * vec4(rotateCenter, 1));
    vec3 newOffset = p - Vec3(rot * vec4(p, 1));
    tran += oldOffset - newOffset;
    rotateCenter = p;
    if (down) Anchor(mouseDown);
    Update();
}

// Vertical field of view in degrees.
void Camera::SetFOV(float deg) {
    fov = deg;
    Update();
}

// Near and far clip distances.
void Camera::SetNearFar(float n, float f) {
    nearDist = n;
    farDist = f;
    Update();
}

// World units per pixel of translation drag.
void Camera::SetSpeed(float s) { tranSpeed = s; }

// The eye is the eye-space origin taken back to world space.
vec3 Camera::Position() const { return Vec3(Inverse(modelview) * vec4(0, 0, 0, 1)); }

// Splits m into rotation (scale dropped), roll and translation about the current rotate centre.
void Camera::SetModelview(const mat4 &m) {
    rot = PureRotation(m);
    roll = -Degrees(LevelingRoll(rot));
    // m's translation = tran + rc - rot*rc.
    tran = MatrixOrigin(m) - rotateCenter + Vec3(rot * vec4(rotateCenter, 1));
    Update();
}

// Rebuilds the matrices from the parts (the model of sec. 8.2).
void Camera::Update() {
    modelview = Translate(tran) * Translate(rotateCenter) * rot * Translate(-rotateCenter);
    persp = Perspective(fov, Aspect(), nearDist, farDist);
    fullview = persp * modelview;
}

// Pixels (origin lower left) to NDC: x in [0,w] to [-1,1], y in [0,h] to [-1,1].
mat4 ScreenMode(int width, int height) {
    return Translate(-1, -1, 0) * Scale(2.f / std::max(width, 1), 2.f / std::max(height, 1), 1);
}

// Projects p, divides by w, and maps NDC to pixels (origin lower left).
vec2 ScreenPoint(vec3 p, const mat4 &fullview, int width, int height, float *zScreen) {
    vec4 q = fullview * vec4(p, 1);
    if (q.w != 0) q = q / q.w;
    if (zScreen) *zScreen = q.z;
    return {(q.x + 1) * .5f * width, (q.y + 1) * .5f * height};
}

}  // namespace abinitio
