// Bezier.cpp: the cubic Bézier curve of chapter 16, by hand (see Bezier.h).
#include "abinitio/Bezier.h"

#include <algorithm>
#include <cmath>

namespace abinitio {

namespace {

// Curvature below this (1/r, in the curve's units) counts as none: an inflection or a straight piece.
constexpr float kFlat = 1e-5f;

// A unit vector perpendicular to unit t, away from the world axis least aligned with t.
vec3 AnyPerpendicular(vec3 t) {
    vec3 a = std::fabs(t.x) <= std::fabs(t.y) && std::fabs(t.x) <= std::fabs(t.z) ? vec3(1, 0, 0)
             : std::fabs(t.y) <= std::fabs(t.z)                                   ? vec3(0, 1, 0)
                                                                                  : vec3(0, 0, 1);
    return normalize(cross(cross(t, a), t));
}

}  // namespace

// de Casteljau (sec. 16.1): P1..P3 on the control segments, P4, P5 between them, P6 on the curve.
vec3 Bezier::Point(float t) const {
    vec3 p1 = lerp(p[0], p[1], t), p2 = lerp(p[1], p[2], t), p3 = lerp(p[2], p[3], t);
    vec3 p4 = lerp(p1, p2, t), p5 = lerp(p2, p3, t);
    return lerp(p4, p5, t);
}

// Equation 16-1 with the symmetric basis functions grouped as the book does.
vec3 Bezier::PolynomialPoint(float t) const {
    float t2 = t * t, t3 = t * t2, x = 1 - t, x2 = x * x, x3 = x * x2;
    return x3 * p[0] + (3 * t * x2) * p[1] + (3 * t2 * x) * p[2] + t3 * p[3];
}

// The derivative of equation 16-1 (sec. 16.2).
vec3 Bezier::Velocity(float t) const {
    float t2 = t * t;
    return (-3 * t2 + 6 * t - 3) * p[0] + (9 * t2 - 12 * t + 3) * p[1] + (-9 * t2 + 6 * t) * p[2] +
           (3 * t2) * p[3];
}

// The second derivative (sec. 16.2).
vec3 Bezier::Acceleration(float t) const {
    return (-6 * t + 6) * p[0] + (18 * t - 12) * p[1] + (-18 * t + 6) * p[2] + (6 * t) * p[3];
}

// a's part perpendicular to v, over |v|^2: the book's normalize(cross(cross(v, a), v)) scaled to 1/r,
// and well defined (zero) where the book's normalize would divide by zero.
vec3 Bezier::Curvature(float t) const {
    vec3 v = Velocity(t), a = Acceleration(t);
    float vv = dot(v, v);
    if (vv < 1e-20f) return vec3(0, 0, 0);
    vec3 perpendicular = a - v * (dot(v, a) / vv);
    return perpendicular / vv;
}

float Bezier::CurvatureMagnitude(float t) const {
    vec3 v = Velocity(t);
    float speed = length(v);
    if (speed < 1e-10f) return 0;
    return length(cross(v, Acceleration(t))) / (speed * speed * speed);
}

vec3 Bezier::PlaneNormal() const {
    // Newell: sum over the closed polygon's edges; robust for non-planar and non-convex polygons.
    vec3 n(0, 0, 0);
    for (int i = 0; i < 4; i++) {
        vec3 a = p[i], b = p[(i + 1) % 4];
        n += vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    float len = length(n);
    return len > 1e-12f ? n / len : vec3(0, 0, 0);
}

CurveFrame Bezier::Frenet(float t) const {
    CurveFrame f;
    f.point = Point(t);
    vec3 v = Velocity(t);
    if (length(v) < 1e-10f) v = Acceleration(t);  // a cusp: the curve leaves along the acceleration
    if (length(v) < 1e-10f) v = p[3] - p[0];
    if (length(v) < 1e-10f) v = vec3(1, 0, 0);  // all four points coincide
    f.tangent = normalize(v);
    vec3 k = Curvature(t);
    if (length(k) > kFlat) {
        f.normal = normalize(k);
    } else {
        f.degenerate = true;
        vec3 plane = PlaneNormal();
        vec3 n = cross(plane, f.tangent);
        f.normal = length(n) > 1e-6f ? normalize(n) : AnyPerpendicular(f.tangent);
    }
    f.binormal = cross(f.tangent, f.normal);
    return f;
}

mat4 Bezier::Frame(float t) const {
    CurveFrame f = Frenet(t);
    return ReferenceFrame(f.tangent, f.normal, f.binormal, f.point);
}

mat4 Bezier::UprightFrame(float t, vec3 up) const {
    CurveFrame f = Frenet(t);  // for its tangent (and fallbacks) only
    vec3 z = up - f.tangent * dot(up, f.tangent);
    z = length(z) > 1e-6f ? normalize(z) : AnyPerpendicular(f.tangent);
    vec3 y = cross(z, f.tangent);
    return ReferenceFrame(f.tangent, y, z, f.point);
}

// The de Casteljau points at t are the control points of both halves (figure 16-6).
void Bezier::Subdivide(float t, Bezier &a, Bezier &b) const {
    vec3 p1 = lerp(p[0], p[1], t), p2 = lerp(p[1], p[2], t), p3 = lerp(p[2], p[3], t);
    vec3 p4 = lerp(p1, p2, t), p5 = lerp(p2, p3, t), p6 = lerp(p4, p5, t);
    vec3 b1 = p[0], b4 = p[3];  // copied first: a or b may be *this
    a = Bezier(b1, p1, p4, p6);
    b = Bezier(p6, p5, p3, b4);
}

void Bezier::Polyline(int n, std::vector<vec3> &points) const {
    n = std::max(n, 1);
    points.resize(size_t(n) + 1);
    for (int k = 0; k <= n; k++) points[size_t(k)] = Point(float(k) / n);
}

float Bezier::ArcLength(float t0, float t1, int n) const {
    n = std::max(n, 1);
    float sum = 0;
    vec3 prev = Point(t0);
    for (int k = 1; k <= n; k++) {
        vec3 q = Point(t0 + (t1 - t0) * float(k) / n);
        sum += length(q - prev);
        prev = q;
    }
    return sum;
}

float Bezier::ParameterAtLength(float s, int n) const {
    n = std::max(n, 1);
    if (s <= 0) return 0;
    float sum = 0;
    vec3 prev = p[0];
    for (int k = 1; k <= n; k++) {
        vec3 q = Point(float(k) / n);
        float chord = length(q - prev);
        if (sum + chord >= s && chord > 0) return (float(k - 1) + (s - sum) / chord) / n;
        sum += chord;
        prev = q;
    }
    return 1;
}

bool JoinC2(Bezier &a, Bezier &b, int changedPoint) {
    if (changedPoint < 0 || changedPoint > 6) return false;
    vec3 &q1 = a.p[1], &q2 = a.p[2], &joint = a.p[3], &q4 = b.p[1], &q5 = b.p[2];
    switch (changedPoint) {
        case 1:
            q5 = q1 + 2 * (q4 - q2);
            break;
        case 5:
            q1 = q5 - 2 * (q4 - q2);
            break;
        case 2:
            q4 = 2 * joint - q2;
            q5 = q1 + 2 * (q4 - q2);
            break;
        case 4:
            q2 = 2 * joint - q4;
            q1 = q5 - 2 * (q4 - q2);
            break;
        case 3: {
            vec3 d = joint - b.p[0];
            q2 += d, q4 += d;
            break;
        }
        default:
            break;
    }
    b.p[0] = joint;
    return true;
}

// x3 B1 + 3t x2 B2 + 3t2 x B3 + t3 B4 with x = 1 - t, as printed in sec. 16.1.
vec3 BezierPoint(float t, vec3 b1, vec3 b2, vec3 b3, vec3 b4) {
    float t2 = t * t, t3 = t * t2, x = 1 - t, x2 = x * x, x3 = x * x2;
    return x3 * b1 + (3 * t * x2) * b2 + (3 * t2 * x) * b3 + t3 * b4;
}

// (-3t2+6t-3)B1 + (9t2-12t+3)B2 + (-9t2+6t)B3 + 3t2 B4 (sec. 16.2).
vec3 BezierTangent(float t, vec3 b1, vec3 b2, vec3 b3, vec3 b4) {
    float t2 = t * t;
    return (-3 * t2 + 6 * t - 3) * b1 + (9 * t2 - 12 * t + 3) * b2 + (-9 * t2 + 6 * t) * b3 + (3 * t2) * b4;
}

}  // namespace abinitio
