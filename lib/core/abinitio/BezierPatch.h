// BezierPatch.h: the parametric patches of chapter 18, written out by hand as the book derives them:
// the bicubic Bézier patch (sec. 18.2) evaluated from its 16 control points (four curves in s, then
// one in t) and from the coefficient matrix C = M B M (sec. 18.6), its tangents and normal (sec. 18.4),
// its subdivision into 4 sub-patches from 49 points (sec. 18.5) and its tessellation into quads
// (sec. 18.7); the Coons patch from 4 boundary curves (sec. 18.1); a reader for Bézier patch files
// (.bpt, e.g. Newell's teapot, sec. 18.3). CPU only: no OpenGL here.
#pragma once
#include <string>
#include <vector>

#include "abinitio/Bezier.h"
#include "abinitio/VecMat.h"

namespace abinitio {

// A bicubic Bézier patch. p[i][j] is the control point i along s and j along t (s, t in [0, 1]):
// P(s, t) = sum_ij B_i(s) B_j(t) p[i][j], with B the cubic Bernstein polynomials. The four
// boundary curves are P(s, 0) (p[0..3][0]), P(s, 1) (p[0..3][3]), P(0, t) (p[0][0..3]), P(1, t) (p[3][0..3]).
class BezierPatch {
public:
    vec3 p[4][4];
    BezierPatch() = default;
    // From 16 points in s-major order: pts[4 * i + j] becomes p[i][j].
    explicit BezierPatch(const vec3 pts[16]);

    // P(s, t) by de Casteljau: each of the four s-curves p[0..3][j] evaluated at s gives four points,
    // the control points of a curve in t, evaluated at t (the book's PointFromCtrlPts).
    vec3 Point(float s, float t) const;
    // The 16 polynomial coefficients C = M B M (sec. 18.6; M is symmetric so M^T = M), one matrix per
    // coordinate: P(s, t) = [s^3 s^2 s 1] C [t^3 t^2 t 1]^T. c[i][j] weighs s^(3-i) t^(3-j).
    void Coefficients(vec3 c[4][4]) const;
    // P(s, t) from the coefficients (the book's PointFromCoeffs); equals Point(s, t) up to rounding.
    vec3 PointFromCoefficients(float s, float t) const;
    // The partial derivatives dP/ds and dP/dt: the velocities of the curves through P in t and s.
    void Tangents(float s, float t, vec3 &ds, vec3 &dt) const;
    // The unit normal dP/ds x dP/dt (sec. 18.4). Where that cross product vanishes (a corner whose
    // boundary collapses to a point, as at the teapot's lid and bottom), the normal is the limit from
    // inside the patch, found by stepping (s, t) toward the patch centre; (0, 0, 1) if the patch
    // itself is degenerate (all points on a line).
    vec3 Normal(float s, float t) const;
    // Point and normal together (what a tessellation needs per vertex).
    void Vertex(float s, float t, vec3 &point, vec3 &normal) const;

    // The curve along s at t = 0 (row 0), t = 1 (row 3), or along t at s = 0 (side 2), s = 1 (side 3):
    // the patch's boundary, a curve of the boundary control points.
    Bezier Boundary(int side) const;

    // The 7 x 7 control points of the subdivided patch (sec. 18.5): each row of 4 split at s = .5 into
    // 7, then each of the 7 columns split at t = .5. q[i][j], i along s, j along t.
    void Subdivide49(vec3 q[7][7]) const;
    // The 4 sub-patches from those 49 points: sub[a + 2b] covers s in [a/2, (a+1)/2] and
    // t in [b/2, (b+1)/2], reparameterized to [0, 1]^2. They meet C2 and reproduce this patch.
    void Subdivide(BezierPatch sub[4]) const;

    // A res x res grid of quads (res at least 1): points and normals at (res+1)^2 vertices, vertex
    // (i, j) at (s, t) = (i/res, j/res) with index i*(res+1)+j; quads (if given) counter-clockwise
    // about dP/ds x dP/dt, and triangles (if given) two per quad.
    void Tessellate(int res, std::vector<vec3> &points, std::vector<vec3> &normals,
                    std::vector<int3> *triangles, std::vector<int4> *quads = nullptr) const;
};

// The Coons patch of sec. 18.1: defined by four connected boundary curves, it is the sum of the two
// ruled surfaces between opposite boundaries minus the bilinear surface of the four corners:
//   P(s, t) = (1-t) c[0](s) + t c[1](s) + (1-s) c[2](t) + s c[3](t)
//             - [(1-s)(1-t) P00 + s(1-t) P10 + (1-s)t P01 + s t P11].
// c[0] is the boundary t = 0 (run in s), c[1] t = 1 (in s), c[2] s = 0 (in t), c[3] s = 1 (in t);
// they must share corners: P00 = c[0].p[0] = c[2].p[0], P10 = c[0].p[3] = c[3].p[0],
// P01 = c[1].p[0] = c[2].p[3], P11 = c[1].p[3] = c[3].p[3]. The corners are read from c[0] and c[1].
class CoonsPatch {
public:
    Bezier c[4];
    CoonsPatch() = default;
    CoonsPatch(const Bezier &t0, const Bezier &t1, const Bezier &s0, const Bezier &s1) : c{t0, t1, s0, s1} {}
    // The 12 boundary control points in order around the patch: ring[0..3] is c[0] (t = 0),
    // ring[3..6] c[3] (s = 1), ring[9..6] c[1] (t = 1, backwards), ring[0], ring[11..9] c[2] (s = 0).
    static CoonsPatch FromRing(const vec3 ring[12]);
    // True when the curves share their corners (within tolerance).
    bool Connected(float tolerance = 1e-5f) const;
    vec3 Point(float s, float t) const;
    void Tangents(float s, float t, vec3 &ds, vec3 &dt) const;
    // Unit dP/ds x dP/dt, with the same fallback at degenerate points as BezierPatch::Normal.
    vec3 Normal(float s, float t) const;
    void Vertex(float s, float t, vec3 &point, vec3 &normal) const;
    // As BezierPatch::Tessellate.
    void Tessellate(int res, std::vector<vec3> &points, std::vector<vec3> &normals,
                    std::vector<int3> *triangles, std::vector<int4> *quads = nullptr) const;
};

// Reads a Bézier patch file (.bpt): the number of patches, then per patch a line "3 3" (the degrees
// in s and t; only bicubic patches are accepted) and 16 lines "x y z", in s-major order. Appends to
// patches; on failure returns false with *error naming the file and line (patches is then unchanged).
bool ReadBezierPatches(const std::string &file, std::vector<BezierPatch> &patches,
                       std::string *error = nullptr);

// The book's patch functions (sec. 18.6), on a 4x4 array of control points ctrlPts[i][j] where, as in
// the book's PointFromCtrlPts and PointFromCoeffs, j runs with s and i with t.
// The coefficients C = M G M of the patch, one matrix per coordinate (the book's SetCoeffs).
void SetCoeffs(const vec3 ctrlPts[4][4], vec3 coeffs[4][4]);
// P(s, t) by five Bezier curve evaluations (BezierPoint).
vec3 PointFromCtrlPts(const vec3 ctrlPts[4][4], float s, float t);
// P(s, t) from the coefficients of SetCoeffs.
vec3 PointFromCoeffs(const vec3 coeffs[4][4], float s, float t);

// The book's free function BezierPatch(s, t, &p, &n) (sec. 18.7) is in namespace book because the
// library's class is abinitio::BezierPatch: a function of that name in namespace abinitio would hide it.
// The book's headers (Bezier.h) put this function, not the class, in the global namespace.
namespace book {
// The point and unit normal (s-tangent x t-tangent, as in sec. 19.3) at (s, t).
void BezierPatch(const vec3 ctrlPts[4][4], float s, float t, vec3 *point, vec3 *normal);
}  // namespace book

}  // namespace abinitio
