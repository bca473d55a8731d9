#include "abinitio/Widgets.h"

#include <cfloat>

namespace abinitio {

namespace {

// Pixel (origin lower left) of a w x h viewport to NDC x, y.
vec2 NDC(float xs, float ys, int w, int h) {
    return {2 * xs / float(w > 0 ? w : 1) - 1, 2 * ys / float(h > 0 ? h : 1) - 1};
}

// Unprojects an NDC point through the inverse of the full view (with the perspective divide).
vec3 Unproject(const mat4 &inverse, vec2 ndc, float z) {
    vec4 q = inverse * vec4(ndc.x, ndc.y, z, 1);
    return q.w != 0 ? Vec3(q) / q.w : Vec3(q);
}

// A parallel projection leaves w alone: its bottom row is (0, 0, 0, 1).
bool IsParallel(const mat4 &persp) { return persp[3] == vec4(0, 0, 0, 1); }

}  // namespace

// NDC z = -1 and +1 are the near and far planes; both unproject onto the pixel's line of sight.
void ScreenLine(float xs, float ys, const mat4 &modelview, const mat4 &persp, int w, int h, vec3 &p1,
                vec3 &p2) {
    mat4 inverse = Inverse(persp * modelview);
    vec2 ndc = NDC(xs, ys, w, h);
    p1 = Unproject(inverse, ndc, -1);
    p2 = Unproject(inverse, ndc, 1);
}

// The eye is where the inverse modelview sends the origin, not the modelview's translation column.
void ScreenRay(float xs, float ys, const mat4 &modelview, const mat4 &persp, int w, int h, vec3 &origin,
               vec3 &v) {
    vec3 p1, p2;
    ScreenLine(xs, ys, modelview, persp, w, h, p1, p2);
    v = normalize(p2 - p1);
    origin = IsParallel(persp) ? p1 : Vec3(Inverse(modelview) * vec4(0, 0, 0, 1));
}

// Projects p to pixels; points at or behind the eye are infinitely far from any pixel.
float ScreenDSq(float x, float y, vec3 p, const mat4 &fullview, int w, int h) {
    vec4 q = fullview * vec4(p, 1);
    if (q.w <= 0) return FLT_MAX;
    vec2 s((q.x / q.w + 1) * .5f * w, (q.y / q.w + 1) * .5f * h);
    vec2 d = s - vec2(x, y);
    return dot(d, d);
}

// Square root of ScreenDSq.
float ScreenD(float x, float y, vec3 p, const mat4 &fullview, int w, int h) {
    return std::sqrt(ScreenDSq(x, y, p, fullview, w, h));
}

// Compares squared distances, so no square root per test.
bool MouseOver(float x, float y, vec3 p, const mat4 &fullview, int w, int h, float proximity) {
    return ScreenDSq(x, y, p, fullview, w, h) <= proximity * proximity;
}

// The 2-D form: p is already in pixels.
bool MouseOver(float x, float y, vec2 p, float proximity) {
    vec2 d = p - vec2(x, y);
    return dot(d, d) <= proximity * proximity;
}

// Solves dot(a + t(b-a) - q, n) = 0 for t.
bool LinePlaneIntersect(vec3 a, vec3 b, vec3 q, vec3 n, vec3 &hit) {
    float denominator = dot(b - a, n);
    if (std::fabs(denominator) < 1e-12f) return false;
    hit = a + (b - a) * (dot(q - a, n) / denominator);
    return true;
}

// Grabs *p (or the origin of *t when p is null).
void Mover::Down(vec3 *p, float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h) {
    point = p;
    transform = nullptr;
    Grab(x, y, modelview, persp, w, h);
}

void Mover::Down(mat4 *t, float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h) {
    point = nullptr;
    transform = t;
    Grab(x, y, modelview, persp, w, h);
}

// The plane is perpendicular to the camera's -z axis (transformed to world by the inverse
// modelview, as sec. 11.2 says), so moving in it keeps the point's depth in the view.
void Mover::Grab(float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h) {
    dragging = IsSet();
    if (!dragging) return;
    planePoint = Point();
    planeNormal = normalize(Vec3(Inverse(modelview) * vec4(0, 0, -1, 0)));
    vec3 p1, p2, hit;
    ScreenLine(x, y, modelview, persp, w, h, p1, p2);
    // Remember how far from the cursor the point was grabbed, so it does not jump on the first drag.
    grabOffset = LinePlaneIntersect(p1, p2, planePoint, planeNormal, hit) ? planePoint - hit : vec3();
}

// Intersects the cursor's line with the plane fixed at Down.
vec3 Mover::Drag(float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h) {
    if (!dragging || !IsSet()) return vec3();
    vec3 p1, p2, hit;
    ScreenLine(x, y, modelview, persp, w, h, p1, p2);
    if (!LinePlaneIntersect(p1, p2, planePoint, planeNormal, hit)) return vec3();
    vec3 old = Point();
    Set(hit + grabOffset);
    return Point() - old;
}

// Along the line of sight from the eye through the point, so its pixel does not change.
vec3 Mover::Wheel(float spin, const mat4 &modelview) {
    if (!IsSet()) return vec3();
    vec3 eye = Vec3(Inverse(modelview) * vec4(0, 0, 0, 1)), old = Point();
    vec3 toward = eye - old;
    if (dot(toward, toward) == 0) return vec3();
    Set(old + toward * (spin * wheelStep));
    if (dragging) planePoint = Point();  // a drag after the wheel stays at the new depth
    return Point() - old;
}

// Drops the point and any drag in progress.
void Mover::Unset() {
    point = nullptr;
    transform = nullptr;
    dragging = false;
}

// A point or a transform is held (optionally: this one).
bool Mover::IsSet(const void *p) const {
    const void *held = point ? (const void *)point : (const void *)transform;
    return held != nullptr && (p == nullptr || p == held);
}

// Position of whatever is held.
vec3 Mover::Point() const { return point ? *point : transform ? MatrixOrigin(*transform) : vec3(); }

// Writes the new position to whichever target was grabbed.
void Mover::Set(vec3 p) {
    if (point) *point = p;
    if (transform) SetMatrixOrigin(*transform, p);
}

}  // namespace abinitio
