// VecMat.cpp: the non-inline matrix functions and transform builders of VecMat.h.
#include "abinitio/VecMat.h"

#include <cstring>
#include <ostream>

namespace abinitio {

// ---------------------------------------------------------------- transpose, determinant, inverse

mat3 Transpose(const mat3 &m) {
    return {m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]};
}

mat4 Transpose(const mat4 &m) {
    mat4 t;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) t[i][j] = m[j][i];
    return t;
}

float Determinant(const mat3 &m) { return dot(m[0], cross(m[1], m[2])); }

namespace {

// The twelve 2x2 minors of the top two rows (s) and the bottom two rows (c) of a row-major 4x4;
// the determinant and every cofactor are built from them (Laplace expansion by complementary minors).
struct Minors4 {
    float s[6], c[6];
    explicit Minors4(const float *a) {
        s[0] = a[0] * a[5] - a[1] * a[4];
        s[1] = a[0] * a[6] - a[2] * a[4];
        s[2] = a[0] * a[7] - a[3] * a[4];
        s[3] = a[1] * a[6] - a[2] * a[5];
        s[4] = a[1] * a[7] - a[3] * a[5];
        s[5] = a[2] * a[7] - a[3] * a[6];
        c[0] = a[8] * a[13] - a[9] * a[12];
        c[1] = a[8] * a[14] - a[10] * a[12];
        c[2] = a[8] * a[15] - a[11] * a[12];
        c[3] = a[9] * a[14] - a[10] * a[13];
        c[4] = a[9] * a[15] - a[11] * a[13];
        c[5] = a[10] * a[15] - a[11] * a[14];
    }
    float Determinant() const {
        return s[0] * c[5] - s[1] * c[4] + s[2] * c[3] + s[3] * c[2] - s[4] * c[1] + s[5] * c[0];
    }
};

}  // namespace

float Determinant(const mat4 &m) { return Minors4(m).Determinant(); }

bool InvertMatrix3x3(const float *in, float *out) {
    mat3 m(in[0], in[1], in[2], in[3], in[4], in[5], in[6], in[7], in[8]);
    // The columns of the inverse are the cross products of pairs of rows, over the determinant.
    vec3 c0 = cross(m[1], m[2]), c1 = cross(m[2], m[0]), c2 = cross(m[0], m[1]);
    float det = dot(m[0], c0);
    if (det == 0 || !std::isfinite(det)) return false;
    mat3 inv = Transpose(mat3(c0, c1, c2)) * (1 / det);
    std::memcpy(out, (const float *)inv, 9 * sizeof(float));  // memcpy: out may alias in
    return true;
}

bool InvertMatrix4x4(const float *a, float *out) {
    Minors4 k(a);
    const float *s = k.s, *c = k.c;
    float det = k.Determinant();
    if (det == 0 || !std::isfinite(det)) return false;
    float d = 1 / det, b[16] = {(a[5] * c[5] - a[6] * c[4] + a[7] * c[3]) * d,
                                (-a[1] * c[5] + a[2] * c[4] - a[3] * c[3]) * d,
                                (a[13] * s[5] - a[14] * s[4] + a[15] * s[3]) * d,
                                (-a[9] * s[5] + a[10] * s[4] - a[11] * s[3]) * d,
                                (-a[4] * c[5] + a[6] * c[2] - a[7] * c[1]) * d,
                                (a[0] * c[5] - a[2] * c[2] + a[3] * c[1]) * d,
                                (-a[12] * s[5] + a[14] * s[2] - a[15] * s[1]) * d,
                                (a[8] * s[5] - a[10] * s[2] + a[11] * s[1]) * d,
                                (a[4] * c[4] - a[5] * c[2] + a[7] * c[0]) * d,
                                (-a[0] * c[4] + a[1] * c[2] - a[3] * c[0]) * d,
                                (a[12] * s[4] - a[13] * s[2] + a[15] * s[0]) * d,
                                (-a[8] * s[4] + a[9] * s[2] - a[11] * s[0]) * d,
                                (-a[4] * c[3] + a[5] * c[1] - a[6] * c[0]) * d,
                                (a[0] * c[3] - a[1] * c[1] + a[2] * c[0]) * d,
                                (-a[12] * s[3] + a[13] * s[1] - a[14] * s[0]) * d,
                                (a[8] * s[3] - a[9] * s[1] + a[10] * s[0]) * d};
    std::memcpy(out, b, sizeof(b));  // b is a copy, so out may alias a
    return true;
}

mat3 Inverse(const mat3 &m) {
    mat3 inv;
    return InvertMatrix3x3(m, inv) ? inv : mat3();
}

mat4 Inverse(const mat4 &m) {
    mat4 inv;
    return InvertMatrix4x4(m, inv) ? inv : mat4();
}

mat3 NormalMatrix(const mat4 &m) { return Transpose(Inverse(mat3(m))); }

// ---------------------------------------------------------------- builders

mat4 Scale(float s) { return Scale(s, s, s); }

mat4 Scale(float x, float y, float z) { return {{x, 0, 0, 0}, {0, y, 0, 0}, {0, 0, z, 0}}; }

mat4 Scale(const vec3 &s) { return Scale(s.x, s.y, s.z); }

mat4 Translate(float x, float y, float z) { return {{1, 0, 0, x}, {0, 1, 0, y}, {0, 0, 1, z}}; }

mat4 Translate(const vec3 &t) { return Translate(t.x, t.y, t.z); }

mat4 RotateX(float degrees) {
    float c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
    return {{1, 0, 0, 0}, {0, c, -s, 0}, {0, s, c, 0}};
}

mat4 RotateY(float degrees) {
    float c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
    return {{c, 0, s, 0}, {0, 1, 0, 0}, {-s, 0, c, 0}};
}

mat4 RotateZ(float degrees) {
    float c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
    return {{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}};
}

mat4 RotateAxis(const vec3 &axis, float degrees) {
    vec3 a = normalize(axis);
    if (a == vec3()) return mat4();
    // Rodrigues: R = c*I + (1-c)*a*a^T + s*[a]x
    float c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees)), t = 1 - c;
    return {{t * a.x * a.x + c, t * a.x * a.y - s * a.z, t * a.x * a.z + s * a.y, 0},
            {t * a.x * a.y + s * a.z, t * a.y * a.y + c, t * a.y * a.z - s * a.x, 0},
            {t * a.x * a.z - s * a.y, t * a.y * a.z + s * a.x, t * a.z * a.z + c, 0}};
}

mat4 Rotate(const vec3 &axis, float degrees) { return RotateAxis(axis, degrees); }

mat4 Perspective(float fovYdegrees, float aspect, float n, float f) {
    float y = 1 / std::tan(Radians(fovYdegrees) / 2);
    return {
        {y / aspect, 0, 0, 0}, {0, y, 0, 0}, {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)}, {0, 0, -1, 0}};
}

mat4 Frustum(float l, float r, float b, float t, float n, float f) {
    return {{2 * n / (r - l), 0, (r + l) / (r - l), 0},
            {0, 2 * n / (t - b), (t + b) / (t - b), 0},
            {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)},
            {0, 0, -1, 0}};
}

mat4 Orthographic(float l, float r, float b, float t, float n, float f) {
    return {{2 / (r - l), 0, 0, -(r + l) / (r - l)},
            {0, 2 / (t - b), 0, -(t + b) / (t - b)},
            {0, 0, -2 / (f - n), -(f + n) / (f - n)}};
}

mat4 LookAt(const vec3 &eye, const vec3 &target, const vec3 &up) {
    // Rows are the camera's right, up and back axes; the last column moves the eye to the origin.
    vec3 f = normalize(target - eye), s = normalize(cross(f, up)), u = cross(s, f);
    return {{s.x, s.y, s.z, -dot(s, eye)}, {u.x, u.y, u.z, -dot(u, eye)}, {-f.x, -f.y, -f.z, dot(f, eye)}};
}

mat4 LookTowards(const vec3 &eye, const vec3 &dir, const vec3 &up) { return LookAt(eye, eye + dir, up); }

mat4 Viewport(float x, float y, float w, float h) {
    return {{w / 2, 0, 0, x + w / 2}, {0, h / 2, 0, y + h / 2}, {0, 0, .5f, .5f}};
}

mat4 ReferenceFrame(const vec3 &x, const vec3 &y, const vec3 &z, const vec3 &o) {
    return {{x.x, y.x, z.x, o.x}, {x.y, y.y, z.y, o.y}, {x.z, y.z, z.z, o.z}};
}

// ---------------------------------------------------------------- printing

std::ostream &operator<<(std::ostream &o, const vec2 &v) { return o << '(' << v.x << ", " << v.y << ')'; }

std::ostream &operator<<(std::ostream &o, const vec3 &v) {
    return o << '(' << v.x << ", " << v.y << ", " << v.z << ')';
}

std::ostream &operator<<(std::ostream &o, const vec4 &v) {
    return o << '(' << v.x << ", " << v.y << ", " << v.z << ", " << v.w << ')';
}

std::ostream &operator<<(std::ostream &o, const mat3 &m) { return o << '[' << m[0] << m[1] << m[2] << ']'; }

std::ostream &operator<<(std::ostream &o, const mat4 &m) {
    return o << '[' << m[0] << m[1] << m[2] << m[3] << ']';
}

}  // namespace abinitio
