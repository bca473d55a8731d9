// Bezier.h: the cubic Bézier curve of chapter 16, written out by hand as the book derives it:
// de Casteljau evaluation (sec. 16.1), the polynomial (Bernstein) form (equation 16-1), velocity and
// acceleration (sec. 16.2), the curvature vector (sec. 16.2 "Curvature"), the Frenet frame (sec. 16.3)
// and the v, n, b frame that lays text along a curve (sec. 17.4), subdivision (sec. 16.4), arc length
// (the curve is not arc-length parameterized, sec. 16.4), a polyline for rendering (sec. 16.7) and
// C2 joining of two curves (sec. 16.6, exercise 16.8 bonus 2). CPU only: no OpenGL here.
#pragma once
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio {

// A unit frame on a curve: x along the tangent, y along the normal (toward the centre of curvature),
// z along the binormal; origin at the curve point. degenerate: the curvature is (near) zero there
// and the normal is a fallback (see Bezier::Frenet).
struct CurveFrame {
    vec3 point, tangent, normal, binormal;
    bool degenerate = false;
};

// A cubic Bézier curve: four control points p[0]..p[3] (the book's B1..B4); t in [0, 1].
class Bezier {
public:
    vec3 p[4];
    Bezier() = default;
    Bezier(vec3 b1, vec3 b2, vec3 b3, vec3 b4) : p{b1, b2, b3, b4} {}

    // The point at t by the de Casteljau construction: three rounds of linear interpolation.
    vec3 Point(float t) const;
    // The same point from the Bernstein polynomials of equation 16-1 (the book's Bezier::Point).
    vec3 PolynomialPoint(float t) const;
    // dP/dt: (-3t2+6t-3)B1 + (9t2-12t+3)B2 + (-9t2+6t)B3 + 3t2 B4; 3(B2-B1) at t = 0.
    vec3 Velocity(float t) const;
    // d2P/dt2: (-6t+6)B1 + (18t-12)B2 + (-18t+6)B3 + 6t B4.
    vec3 Acceleration(float t) const;
    // The curvature vector: toward the centre of the osculating circle, of length 1/r (the
    // acceleration's part perpendicular to the velocity, divided by |v|^2). Zero at an inflection or
    // on a straight piece, and where the velocity vanishes.
    vec3 Curvature(float t) const;
    // |v x a| / |v|^3 = 1/r, the curvature vector's length.
    float CurvatureMagnitude(float t) const;

    // The Frenet frame (sec. 16.3): tangent v/|v|, normal toward the centre of curvature, binormal
    // tangent x normal (the direction of v x a). Fallback where the curvature is (near) zero (an
    // inflection, a straight curve): the normal is taken perpendicular to the tangent within the plane
    // of the control polygon (normal = PlaneNormal() x tangent), or, for control points on one line,
    // perpendicular to the tangent and to the world axis least aligned with it; degenerate is then set.
    // Where the velocity is zero, the tangent is the direction of the acceleration instead.
    CurveFrame Frenet(float t) const;
    // The book's v, n, b frame (sec. 17.4) as a matrix: it maps the x-axis to the tangent, y to the
    // normal, z to the binormal and the origin to Point(t). Readable text along the curve, but on
    // either side of an inflection the normal points to opposite sides, so the text flips there.
    mat4 Frame(float t) const;
    // The remedy for the inflection (sec. 17.4 bonus): x along the tangent, z along `up` made
    // perpendicular to it (e.g. the normal of a planar curve's plane, toward the viewer), y = z x x.
    // The y-axis never changes sides as the curvature does, so characters do not flip.
    mat4 UprightFrame(float t, vec3 up) const;
    // The unit normal of the control polygon's plane (Newell's method, oriented by the polygon's
    // winding p0->p1->p2->p3); (0, 0, 0) if the control points lie on one line.
    vec3 PlaneNormal() const;

    // Splits the curve at t into a (t' in 0..1 covers 0..t) and b (covers t..1) with the de
    // Casteljau points (sec. 16.4, figure 16-6).
    void Subdivide(float t, Bezier &a, Bezier &b) const;
    // n+1 points at t = k/n, k = 0..n, for one GL_LINE_STRIP (sec. 16.7); n is at least 1.
    void Polyline(int n, std::vector<vec3> &points) const;

    // Length of the curve between t0 and t1, summed over n chords (chords converge fast for a cubic).
    float ArcLength(float t0 = 0, float t1 = 1, int n = 200) const;
    // The parameter t at which the arc length from t = 0 reaches s (clamped to 0..1), found on a
    // table of n chords and interpolated within the chord.
    float ParameterAtLength(float s, int n = 200) const;
};

// Keeps two curves that share a joint (a.p[3] == b.p[0]) C2 at the joint after one control point
// moved. The seven points are numbered 0..6: a.p[0..3], then b.p[1..3]. The constraints are those of
// sec. 16.6 and exercise 16.8 bonus 2 (a.p[2], joint, b.p[1] collinear with the joint midway: equal
// velocity) plus equal acceleration, which needs b.p[2] = a.p[1] + 2(b.p[1] - a.p[2]).
// What moves to restore them, by the point that changed:
//   0, 6: nothing (end points do not affect the joint);
//   1 (a.p[1]): b.p[2];   5 (b.p[2]): a.p[1];
//   2 (a.p[2]): b.p[1] mirrors it about the joint, then b.p[2];
//   4 (b.p[1]): a.p[2] mirrors it, then a.p[1];
//   3 (the joint, written into a.p[3]; b.p[0] still holds where it was): a.p[2], b.p[1] and b.p[0]
//     move with it (a.p[1], b.p[2] stay, which keeps equal acceleration too).
// Returns false (and changes nothing) for changedPoint outside 0..6.
bool JoinC2(Bezier &a, Bezier &b, int changedPoint);

// The book's free function (sec. 16.1, 16.7, 18.6): the point at t of the curve with control points
// b1..b4, by the symmetric Bernstein form the book prints.
vec3 BezierPoint(float t, vec3 b1, vec3 b2, vec3 b3, vec3 b4);
// Its derivative dP/dt at t (sec. 16.2), used for the book's patch normals.
vec3 BezierTangent(float t, vec3 b1, vec3 b2, vec3 b3, vec3 b4);

}  // namespace abinitio
