// Quaternion.h: unit quaternions for rotation and the key-frame interpolation of chapter 21.
//
// Conventions (fixed against the original, see book-api.md 3.6 item 8):
// - The default quaternion is the identity rotation (0,0,0,1), not zero.
// - Quaternion(axis, angle) takes RADIANS (as the book's arcball code does); the mat4 builders take degrees.
// - Rotation is active and matches mat*vec: Quaternion(RotateY(30)).GetMatrix() == RotateY(30), and
//   q1*q2 rotates by q2 first, like the matrix product. (q and -q are the same rotation.)
// - Slerp takes the shorter arc.
#pragma once

#include "abinitio/VecMat.h"

namespace abinitio {

struct Quaternion {
    float x = 0, y = 0, z = 0, w = 1;  // vector part (x, y, z), scalar part w
    // Identity rotation.
    Quaternion() = default;
    // From components (not normalized here).
    Quaternion(float x, float y, float z, float w) : x(x), y(y), z(z), w(w) {}
    // Counter-clockwise rotation by `radians` about axis (normalized here; a zero axis gives identity).
    Quaternion(const vec3 &axis, float radians);
    // From a pure rotation matrix (Shepperd's method: stable for every angle, including 180 degrees).
    explicit Quaternion(const mat3 &rotation);
    // From the upper 3x3 of a rotation matrix times a uniform scale (the scale is divided out first).
    explicit Quaternion(const mat4 &m);

    // Rotation matrix (expects a unit quaternion).
    mat3 Get3x3() const;
    mat4 GetMatrix() const;
    // Rewrites the upper 3x3 of m with scale times this rotation, keeping m's translation.
    void SetMatrix(mat4 &m, float scale = 1) const;

    // Hamilton product: (q1*q2) rotates by q2, then by q1.
    Quaternion operator*(const Quaternion &q) const;
    Quaternion operator*(float s) const { return {x * s, y * s, z * s, w * s}; }
    Quaternion operator+(const Quaternion &q) const { return {x + q.x, y + q.y, z + q.z, w + q.w}; }
    Quaternion operator-() const { return {-x, -y, -z, -w}; }
    bool operator==(const Quaternion &q) const { return x == q.x && y == q.y && z == q.z && w == q.w; }
    bool operator!=(const Quaternion &q) const { return !(*this == q); }

    // The inverse rotation of a unit quaternion.
    Quaternion Conjugate() const { return {-x, -y, -z, w}; }
    // Squared length x^2+y^2+z^2+w^2 (the book's name and meaning).
    float Norm() const { return x * x + y * y + z * z + w * w; }
    // Length.
    float Length() const;
    // Scales this to unit length in place and returns it; a zero quaternion becomes the identity.
    Quaternion &Normalize();
    // Rotates v (expects a unit quaternion).
    vec3 RotateVector(const vec3 &v) const;
    // Book form: sets *this to Slerp(q0, q1, t).
    void Slerp(const Quaternion &q0, const Quaternion &q1, float t);
};

// Scalar on the left.
inline Quaternion operator*(float s, const Quaternion &q) { return q * s; }

// 4-D dot product: the cosine of half the angle between two unit rotations.
inline float Dot(const Quaternion &a, const Quaternion &b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

// Spherical linear interpolation along the shorter arc: q0 at t = 0, q1 (or -q1) at t = 1.
// Nearly parallel inputs fall back to normalized lerp.
Quaternion Slerp(const Quaternion &q0, const Quaternion &q1, float t);

// A reference frame stored as parts so it interpolates well: M = Translate(position)*Scale(scale)*rotation.
struct Frame {
    vec3 position;
    float scale = 1;
    Quaternion orientation;
    // Identity frame, or from parts (as the book builds it from MatrixOrigin, MatrixScale, Quaternion).
    Frame(const vec3 &position = vec3(), float scale = 1, const Quaternion &orientation = Quaternion())
        : position(position), scale(scale), orientation(orientation) {}
    // The frame as a matrix.
    mat4 GetMatrix() const;
};

// Lerps position and scale, slerps orientation.
Frame Interpolate(const Frame &a, const Frame &b, float t);

}  // namespace abinitio
