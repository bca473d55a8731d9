// Quaternion.cpp: conversions, products and interpolation for Quaternion.h.
#include "abinitio/Quaternion.h"

namespace abinitio {

Quaternion::Quaternion(const vec3 &axis, float radians) {
    vec3 a = normalize(axis);
    if (a == vec3()) return;  // stays identity
    vec3 v = a * std::sin(radians / 2);
    *this = Quaternion(v.x, v.y, v.z, std::cos(radians / 2));
}

Quaternion::Quaternion(const mat3 &m) {
    // 4w^2 = 1+trace, 4x^2 = 1+m00-m11-m22, ... Solve for the largest of the four (never near zero),
    // then get the others from sums and differences of off-diagonal terms.
    float t = m[0][0] + m[1][1] + m[2][2];
    if (t >= m[0][0] && t >= m[1][1] && t >= m[2][2]) {
        float s = 2 * std::sqrt(1 + t);  // 4w
        *this = {(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4};
    } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
        float s = 2 * std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]);  // 4x
        *this = {s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s};
    } else if (m[1][1] >= m[2][2]) {
        float s = 2 * std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]);  // 4y
        *this = {(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s};
    } else {
        float s = 2 * std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]);  // 4z
        *this = {(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s};
    }
    Normalize();  // absorbs rounding in a not-quite-orthonormal input
}

Quaternion::Quaternion(const mat4 &m) {
    float s = MatrixScale(m);
    *this = Quaternion(s > 0 ? mat3(m) * (1 / s) : mat3(m));
}

mat3 Quaternion::Get3x3() const {
    float xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y,
          wz = w * z;
    return {1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy), 2 * (xy + wz),    1 - 2 * (xx + zz),
            2 * (yz - wx),     2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy)};
}

mat4 Quaternion::GetMatrix() const { return mat4(Get3x3()); }

void Quaternion::SetMatrix(mat4 &m, float scale) const {
    mat3 r = Get3x3();
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) m[i][j] = scale * r[i][j];
}

Quaternion Quaternion::operator*(const Quaternion &q) const {
    // (v1, w1)(v2, w2) = (w1 v2 + w2 v1 + v1 x v2, w1 w2 - v1.v2)
    return {w * q.x + x * q.w + y * q.z - z * q.y, w * q.y - x * q.z + y * q.w + z * q.x,
            w * q.z + x * q.y - y * q.x + z * q.w, w * q.w - x * q.x - y * q.y - z * q.z};
}

float Quaternion::Length() const { return std::sqrt(Norm()); }

Quaternion &Quaternion::Normalize() {
    float l = Length();
    *this = l > 0 ? *this * (1 / l) : Quaternion();
    return *this;
}

vec3 Quaternion::RotateVector(const vec3 &v) const {
    // v + 2 q x (q x v + w v), the expanded form of q v q*
    vec3 q(x, y, z);
    return v + 2.f * cross(q, cross(q, v) + w * v);
}

void Quaternion::Slerp(const Quaternion &q0, const Quaternion &q1, float t) {
    *this = abinitio::Slerp(q0, q1, t);
}

Quaternion Slerp(const Quaternion &q0, const Quaternion &q1, float t) {
    float d = Dot(q0, q1);
    Quaternion b = d < 0 ? -q1 : q1;  // q and -q are the same rotation: take the shorter way round
    d = std::fabs(d);
    if (d > 0.9995f) return (q0 * (1 - t) + b * t).Normalize();  // sin(angle) ~ 0: lerp is exact enough
    float a = std::acos(d), s = std::sin(a);
    return q0 * (std::sin((1 - t) * a) / s) + b * (std::sin(t * a) / s);
}

mat4 Frame::GetMatrix() const { return Translate(position) * Scale(scale) * orientation.GetMatrix(); }

Frame Interpolate(const Frame &a, const Frame &b, float t) {
    return {lerp(a.position, b.position, t), a.scale + (b.scale - a.scale) * t,
            Slerp(a.orientation, b.orientation, t)};
}

}  // namespace abinitio
