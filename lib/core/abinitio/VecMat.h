// VecMat.h: vectors and matrices with the conventions of Bloomenthal's "Computer Graphics:
// Implementation and Explanation", so the book's fragments compile after `using namespace abinitio;`.
//
// Conventions:
// - vec2/vec3/vec4 are plain contiguous floats; mat3/mat4 store ROWS (m[i][j] is row i, column j).
// - Vectors are columns: M*p transforms p, and A*B applies B first. Translation lives in m[0..2][3].
// - (const float*)m gives the 16 floats in ROW order; upload with glUniformMatrix4fv(loc, 1, GL_TRUE, m).
// - Every angle a builder takes is in degrees (Quaternion(axis, radians) is the one exception).
// Fixed against the original header: vec4*vec4 multiplies w by w, normalize() and Inverse() are safe on
// zero or singular input, and no macros or global X/Y/Z/_PI constants leak out.
#pragma once

#include <cmath>
#include <iosfwd>

namespace abinitio {

constexpr float Pi = 3.14159265358979f;

// Degrees to radians.
constexpr float Radians(float degrees) { return degrees * (Pi / 180.f); }
// Radians to degrees.
constexpr float Degrees(float radians) { return radians * (180.f / Pi); }

// ---------------------------------------------------------------- vectors

struct vec2 {
    float x, y;
    // Zero vector.
    vec2() : x(0), y(0) {}
    // Every component set to s.
    explicit vec2(float s) : x(s), y(s) {}
    // From components.
    vec2(float x, float y) : x(x), y(y) {}
    // From two contiguous floats.
    explicit vec2(const float *v) : x(v[0]), y(v[1]) {}
    // Component access by index (0..1).
    float &operator[](int i) { return (&x)[i]; }
    const float &operator[](int i) const { return (&x)[i]; }
    // The components as an array, for glUniform2fv and friends.
    operator float *() { return &x; }
    operator const float *() const { return &x; }
    vec2 operator-() const { return {-x, -y}; }
    vec2 operator+(const vec2 &v) const { return {x + v.x, y + v.y}; }
    vec2 operator-(const vec2 &v) const { return {x - v.x, y - v.y}; }
    vec2 operator*(float s) const { return {x * s, y * s}; }
    vec2 operator/(float s) const { return {x / s, y / s}; }
    // Component-wise product and quotient (not a dot product).
    vec2 operator*(const vec2 &v) const { return {x * v.x, y * v.y}; }
    vec2 operator/(const vec2 &v) const { return {x / v.x, y / v.y}; }
    vec2 &operator+=(const vec2 &v) { return *this = *this + v; }
    vec2 &operator-=(const vec2 &v) { return *this = *this - v; }
    vec2 &operator*=(const vec2 &v) { return *this = *this * v; }
    vec2 &operator/=(const vec2 &v) { return *this = *this / v; }
    vec2 &operator*=(float s) { return *this = *this * s; }
    vec2 &operator/=(float s) { return *this = *this / s; }
    bool operator==(const vec2 &v) const { return x == v.x && y == v.y; }
    bool operator!=(const vec2 &v) const { return !(*this == v); }
};

struct vec3 {
    float x, y, z;
    // Zero vector.
    vec3() : x(0), y(0), z(0) {}
    // Every component set to s.
    explicit vec3(float s) : x(s), y(s), z(s) {}
    // From components.
    vec3(float x, float y, float z) : x(x), y(y), z(z) {}
    // From three contiguous floats.
    explicit vec3(const float *v) : x(v[0]), y(v[1]), z(v[2]) {}
    // Promotion of a 2-D point or direction.
    vec3(const vec2 &v, float z = 0) : x(v.x), y(v.y), z(z) {}
    // Component access by index (0..2).
    float &operator[](int i) { return (&x)[i]; }
    const float &operator[](int i) const { return (&x)[i]; }
    // The components as an array, for glUniform3fv and friends.
    operator float *() { return &x; }
    operator const float *() const { return &x; }
    vec3 operator-() const { return {-x, -y, -z}; }
    vec3 operator+(const vec3 &v) const { return {x + v.x, y + v.y, z + v.z}; }
    vec3 operator-(const vec3 &v) const { return {x - v.x, y - v.y, z - v.z}; }
    vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
    vec3 operator/(float s) const { return {x / s, y / s, z / s}; }
    // Component-wise product and quotient (not a dot product).
    vec3 operator*(const vec3 &v) const { return {x * v.x, y * v.y, z * v.z}; }
    vec3 operator/(const vec3 &v) const { return {x / v.x, y / v.y, z / v.z}; }
    vec3 &operator+=(const vec3 &v) { return *this = *this + v; }
    vec3 &operator-=(const vec3 &v) { return *this = *this - v; }
    vec3 &operator*=(const vec3 &v) { return *this = *this * v; }
    vec3 &operator/=(const vec3 &v) { return *this = *this / v; }
    vec3 &operator*=(float s) { return *this = *this * s; }
    vec3 &operator/=(float s) { return *this = *this / s; }
    bool operator==(const vec3 &v) const { return x == v.x && y == v.y && z == v.z; }
    bool operator!=(const vec3 &v) const { return !(*this == v); }
};

struct vec4 {
    float x, y, z, w;
    // Zero vector (w is 0 too).
    vec4() : x(0), y(0), z(0), w(0) {}
    // Every component set to s.
    explicit vec4(float s) : x(s), y(s), z(s), w(s) {}
    // From components.
    vec4(float x, float y, float z, float w) : x(x), y(y), z(z), w(w) {}
    // From four contiguous floats.
    explicit vec4(const float *v) : x(v[0]), y(v[1]), z(v[2]), w(v[3]) {}
    // Promotion: a point by default (w = 1); pass w = 0 for a direction.
    vec4(const vec3 &v, float w = 1) : x(v.x), y(v.y), z(v.z), w(w) {}
    // Promotion of a 2-D point.
    vec4(const vec2 &v, float z = 0, float w = 1) : x(v.x), y(v.y), z(z), w(w) {}
    // Component access by index (0..3).
    float &operator[](int i) { return (&x)[i]; }
    const float &operator[](int i) const { return (&x)[i]; }
    // The components as an array, for glUniform4fv and friends.
    operator float *() { return &x; }
    operator const float *() const { return &x; }
    vec4 operator-() const { return {-x, -y, -z, -w}; }
    vec4 operator+(const vec4 &v) const { return {x + v.x, y + v.y, z + v.z, w + v.w}; }
    vec4 operator-(const vec4 &v) const { return {x - v.x, y - v.y, z - v.z, w - v.w}; }
    vec4 operator*(float s) const { return {x * s, y * s, z * s, w * s}; }
    vec4 operator/(float s) const { return {x / s, y / s, z / s, w / s}; }
    // Component-wise product and quotient; w*w (the original used w*z).
    vec4 operator*(const vec4 &v) const { return {x * v.x, y * v.y, z * v.z, w * v.w}; }
    vec4 operator/(const vec4 &v) const { return {x / v.x, y / v.y, z / v.z, w / v.w}; }
    vec4 &operator+=(const vec4 &v) { return *this = *this + v; }
    vec4 &operator-=(const vec4 &v) { return *this = *this - v; }
    vec4 &operator*=(const vec4 &v) { return *this = *this * v; }
    vec4 &operator/=(const vec4 &v) { return *this = *this / v; }
    vec4 &operator*=(float s) { return *this = *this * s; }
    vec4 &operator/=(float s) { return *this = *this / s; }
    bool operator==(const vec4 &v) const { return x == v.x && y == v.y && z == v.z && w == v.w; }
    bool operator!=(const vec4 &v) const { return !(*this == v); }
};

// Scalar on the left, as in 2*v or (1-t)*a.
inline vec2 operator*(float s, const vec2 &v) { return v * s; }
inline vec3 operator*(float s, const vec3 &v) { return v * s; }
inline vec4 operator*(float s, const vec4 &v) { return v * s; }

// Dot (inner) product.
inline float dot(const vec2 &a, const vec2 &b) { return a.x * b.x + a.y * b.y; }
inline float dot(const vec3 &a, const vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float dot(const vec4 &a, const vec4 &b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

// Right-handed cross product.
inline vec3 cross(const vec3 &a, const vec3 &b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// z of the 3-D cross product of two 2-D vectors: positive when b is counter-clockwise from a.
inline float cross(const vec2 &a, const vec2 &b) { return a.x * b.y - a.y * b.x; }

// Euclidean length.
inline float length(const vec2 &v) { return std::sqrt(dot(v, v)); }
inline float length(const vec3 &v) { return std::sqrt(dot(v, v)); }
inline float length(const vec4 &v) { return std::sqrt(dot(v, v)); }

// Unit vector in v's direction; a zero-length v comes back unchanged (zero), never NaN.
inline vec2 normalize(const vec2 &v) {
    float l = length(v);
    return l > 0 ? v / l : v;
}
inline vec3 normalize(const vec3 &v) {
    float l = length(v);
    return l > 0 ? v / l : v;
}
inline vec4 normalize(const vec4 &v) {
    float l = length(v);
    return l > 0 ? v / l : v;
}

// Linear interpolation: a at t = 0, b at t = 1.
inline vec2 lerp(const vec2 &a, const vec2 &b, float t) { return a + (b - a) * t; }
inline vec3 lerp(const vec3 &a, const vec3 &b, float t) { return a + (b - a) * t; }
inline vec4 lerp(const vec4 &a, const vec4 &b, float t) { return a + (b - a) * t; }

// Drop components (no perspective divide).
inline vec2 Vec2(const vec4 &v) { return {v.x, v.y}; }
inline vec3 Vec3(const vec4 &v) { return {v.x, v.y, v.z}; }

// ---------------------------------------------------------------- integer tuples (mesh indices)

struct int2 {
    int i1, i2;
    int2(int i1 = 0, int i2 = 0) : i1(i1), i2(i2) {}
    int &operator[](int i) { return (&i1)[i]; }
    const int &operator[](int i) const { return (&i1)[i]; }
    bool operator==(const int2 &v) const { return i1 == v.i1 && i2 == v.i2; }
    bool operator!=(const int2 &v) const { return !(*this == v); }
    int2 operator+(const int2 &v) const { return {i1 + v.i1, i2 + v.i2}; }
    int2 operator-(const int2 &v) const { return {i1 - v.i1, i2 - v.i2}; }
};

struct int3 {
    int i1, i2, i3;
    int3(int i1 = 0, int i2 = 0, int i3 = 0) : i1(i1), i2(i2), i3(i3) {}
    int &operator[](int i) { return (&i1)[i]; }
    const int &operator[](int i) const { return (&i1)[i]; }
    bool operator==(const int3 &v) const { return i1 == v.i1 && i2 == v.i2 && i3 == v.i3; }
    bool operator!=(const int3 &v) const { return !(*this == v); }
    int3 operator+(const int3 &v) const { return {i1 + v.i1, i2 + v.i2, i3 + v.i3}; }
    int3 operator-(const int3 &v) const { return {i1 - v.i1, i2 - v.i2, i3 - v.i3}; }
};

struct int4 {
    int i1, i2, i3, i4;
    int4(int i1 = 0, int i2 = 0, int i3 = 0, int i4 = 0) : i1(i1), i2(i2), i3(i3), i4(i4) {}
    int &operator[](int i) { return (&i1)[i]; }
    const int &operator[](int i) const { return (&i1)[i]; }
    bool operator==(const int4 &v) const { return i1 == v.i1 && i2 == v.i2 && i3 == v.i3 && i4 == v.i4; }
    bool operator!=(const int4 &v) const { return !(*this == v); }
    int4 operator+(const int4 &v) const { return {i1 + v.i1, i2 + v.i2, i3 + v.i3, i4 + v.i4}; }
    int4 operator-(const int4 &v) const { return {i1 - v.i1, i2 - v.i2, i3 - v.i3, i4 - v.i4}; }
};

// ---------------------------------------------------------------- matrices (row storage)

struct mat4;

struct mat3 {
    vec3 row[3];
    // Identity.
    mat3() : mat3(1.f) {}
    // d on the diagonal, 0 elsewhere.
    explicit mat3(float d) : row{{d, 0, 0}, {0, d, 0}, {0, 0, d}} {}
    // From three rows.
    mat3(const vec3 &r0, const vec3 &r1, const vec3 &r2) : row{r0, r1, r2} {}
    // Nine floats in row order.
    mat3(float a, float b, float c, float d, float e, float f, float g, float h, float i)
        : row{{a, b, c}, {d, e, f}, {g, h, i}} {}
    // Upper-left 3x3 of a mat4.
    explicit mat3(const mat4 &m);
    // Row i; m[i][j] is row i, column j.
    vec3 &operator[](int i) { return row[i]; }
    const vec3 &operator[](int i) const { return row[i]; }
    // The 9 floats in row order.
    operator float *() { return &row[0].x; }
    operator const float *() const { return &row[0].x; }
    mat3 operator*(float s) const { return {row[0] * s, row[1] * s, row[2] * s}; }
    // Column-vector transform: the result's component i is dot(row i, v).
    vec3 operator*(const vec3 &v) const { return {dot(row[0], v), dot(row[1], v), dot(row[2], v)}; }
    // Matrix product; (A*B)*v == A*(B*v). Row i of the product mixes B's rows with row i's weights.
    mat3 operator*(const mat3 &b) const {
        mat3 r;
        for (int i = 0; i < 3; i++)
            r.row[i] = b.row[0] * row[i].x + b.row[1] * row[i].y + b.row[2] * row[i].z;
        return r;
    }
    mat3 &operator*=(const mat3 &b) { return *this = *this * b; }
    bool operator==(const mat3 &m) const {
        return row[0] == m.row[0] && row[1] == m.row[1] && row[2] == m.row[2];
    }
    bool operator!=(const mat3 &m) const { return !(*this == m); }
};

struct mat4 {
    vec4 row[4];
    // Identity.
    mat4() : mat4(1.f) {}
    // d on the diagonal, 0 elsewhere.
    explicit mat4(float d) : row{{d, 0, 0, 0}, {0, d, 0, 0}, {0, 0, d, 0}, {0, 0, 0, d}} {}
    // From rows; the last defaults to (0,0,0,1), as for an affine transform.
    mat4(const vec4 &r0, const vec4 &r1, const vec4 &r2, const vec4 &r3 = vec4(0, 0, 0, 1))
        : row{r0, r1, r2, r3} {}
    // Sixteen floats in row order.
    mat4(float a, float b, float c, float d, float e, float f, float g, float h, float i, float j, float k,
         float l, float m, float n, float o, float p)
        : row{{a, b, c, d}, {e, f, g, h}, {i, j, k, l}, {m, n, o, p}} {}
    // m in the upper left, identity elsewhere (no translation).
    explicit mat4(const mat3 &m) : row{vec4(m[0], 0), vec4(m[1], 0), vec4(m[2], 0), {0, 0, 0, 1}} {}
    // Row i; m[i][j] is row i, column j.
    vec4 &operator[](int i) { return row[i]; }
    const vec4 &operator[](int i) const { return row[i]; }
    // The 16 floats in row order (row[0].x first).
    operator float *() { return &row[0].x; }
    operator const float *() const { return &row[0].x; }
    mat4 operator*(float s) const { return {row[0] * s, row[1] * s, row[2] * s, row[3] * s}; }
    // Column-vector transform: the result's component i is dot(row i, v).
    vec4 operator*(const vec4 &v) const {
        return {dot(row[0], v), dot(row[1], v), dot(row[2], v), dot(row[3], v)};
    }
    // Matrix product; (A*B)*v == A*(B*v). Written as row combinations so it vectorizes.
    mat4 operator*(const mat4 &b) const {
        mat4 r;
        for (int i = 0; i < 4; i++)
            r.row[i] = b.row[0] * row[i].x + b.row[1] * row[i].y + b.row[2] * row[i].z + b.row[3] * row[i].w;
        return r;
    }
    mat4 &operator*=(const mat4 &b) { return *this = *this * b; }
    bool operator==(const mat4 &m) const {
        return row[0] == m.row[0] && row[1] == m.row[1] && row[2] == m.row[2] && row[3] == m.row[3];
    }
    bool operator!=(const mat4 &m) const { return !(*this == m); }
};

inline mat3::mat3(const mat4 &m) : row{Vec3(m[0]), Vec3(m[1]), Vec3(m[2])} {}

inline mat3 operator*(float s, const mat3 &m) { return m * s; }
inline mat4 operator*(float s, const mat4 &m) { return m * s; }

// ---------------------------------------------------------------- matrix functions (VecMat.cpp)

// Rows become columns.
mat3 Transpose(const mat3 &m);
mat4 Transpose(const mat4 &m);

// Determinant.
float Determinant(const mat3 &m);
float Determinant(const mat4 &m);

// Inverse by cofactors; returns false (and leaves out alone) when the determinant is 0 or not finite.
// Near-singular input yields large values, as with glm. Arrays are 9 or 16 floats, any consistent order.
bool InvertMatrix3x3(const float *in, float *out);
bool InvertMatrix4x4(const float *in, float *out);

// Inverse; the identity for singular input (never NaN).
mat3 Inverse(const mat3 &m);
mat4 Inverse(const mat4 &m);
// The book's name for Inverse (sec. 14.2: M = P*Invert(T)).
inline mat3 Invert(const mat3 &m) { return Inverse(m); }
inline mat4 Invert(const mat4 &m) { return Inverse(m); }

// Transpose of the inverse of the upper-left 3x3: transforms normals under non-uniform scale.
mat3 NormalMatrix(const mat4 &m);

// ---------------------------------------------------------------- transform builders (degrees)

// Uniform scale.
mat4 Scale(float s);
// Per-axis scale.
mat4 Scale(float x, float y, float z);
mat4 Scale(const vec3 &s);

// Translation (the last column).
mat4 Translate(float x, float y, float z);
mat4 Translate(const vec3 &t);

// Counter-clockwise rotation about a principal axis, looking down the axis toward the origin.
mat4 RotateX(float degrees);
mat4 RotateY(float degrees);
mat4 RotateZ(float degrees);

// Counter-clockwise rotation about an arbitrary axis (normalized here); identity for a zero axis.
mat4 RotateAxis(const vec3 &axis, float degrees);
// Same as RotateAxis.
mat4 Rotate(const vec3 &axis, float degrees);

// Perspective projection to the GL clip cube (z in [-1,1]), eye looking down -z; = glm::perspective.
mat4 Perspective(float fovYdegrees, float aspect, float nearDist, float farDist);

// Off-center perspective projection; = glFrustum / glm::frustum.
mat4 Frustum(float left, float right, float bottom, float top, float nearDist, float farDist);

// Parallel projection to the GL clip cube; = glOrtho / glm::ortho.
mat4 Orthographic(float left, float right, float bottom, float top, float nearDist = -1, float farDist = 1);

// View matrix sending eye to the origin, looking down -z with up roughly +y; = glm::lookAt.
mat4 LookAt(const vec3 &eye, const vec3 &target, const vec3 &up = vec3(0, 1, 0));
// View matrix looking from eye along dir.
mat4 LookTowards(const vec3 &eye, const vec3 &dir, const vec3 &up = vec3(0, 1, 0));

// Maps NDC [-1,1]^3 (after the perspective divide) to window coordinates: x to [x, x+w], y to [y, y+h]
// (pixels, y up as in glViewport) and z to [0,1] (the default glDepthRange).
mat4 Viewport(float x, float y, float w, float h);

// Frame with the given axes as columns and origin as translation.
mat4 ReferenceFrame(const vec3 &x, const vec3 &y, const vec3 &z, const vec3 &origin);

// The translation column.
inline vec3 MatrixOrigin(const mat4 &m) { return {m[0][3], m[1][3], m[2][3]}; }
// Overwrites the translation column.
inline void SetMatrixOrigin(mat4 &m, const vec3 &o) {
    m[0][3] = o.x;
    m[1][3] = o.y;
    m[2][3] = o.z;
}
// Uniform scale of the upper 3x3: cube root of |determinant| (exact for rotation times uniform scale).
inline float MatrixScale(const mat4 &m) { return std::cbrt(std::fabs(Determinant(mat3(m)))); }

// ---------------------------------------------------------------- printing (VecMat.cpp; for tests and logs)

std::ostream &operator<<(std::ostream &o, const vec2 &v);
std::ostream &operator<<(std::ostream &o, const vec3 &v);
std::ostream &operator<<(std::ostream &o, const vec4 &v);
std::ostream &operator<<(std::ostream &o, const mat3 &m);
std::ostream &operator<<(std::ostream &o, const mat4 &m);

}  // namespace abinitio
