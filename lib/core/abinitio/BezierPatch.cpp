// BezierPatch.cpp: Bézier and Coons patches (chapter 18) and the .bpt reader; see BezierPatch.h.
#include "abinitio/BezierPatch.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace abinitio {

namespace {

// The cubic Bernstein weights at t (equation 16-1): (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3.
void Bernstein(float t, float b[4]) {
    float u = 1 - t;
    b[0] = u * u * u, b[1] = 3 * t * u * u, b[2] = 3 * t * t * u, b[3] = t * t * t;
}

// Their derivatives d/dt: the weights that make a Bézier velocity.
void BernsteinDerivative(float t, float d[4]) {
    float u = 1 - t;
    d[0] = -3 * u * u, d[1] = 3 * u * u - 6 * t * u, d[2] = 6 * t * u - 3 * t * t, d[3] = 3 * t * t;
}

// The unit cross product of the tangents, or, where it vanishes (a collapsed edge), the same taken a
// little inside the patch, stepping farther toward the centre until it is defined. size: the extent
// of the control points; a tangent shorter than 1e-4 of it is rounding noise (a collapsed edge's
// tangent is a sum of equal points with weights that cancel), and its direction means nothing.
template <typename Surface>
vec3 SurfaceNormal(const Surface &surface, float s, float t, float size) {
    float small = 1e-4f * size;
    for (float step = 0; step <= .5f; step = step == 0 ? 1e-3f : step * 2) {
        float ss = s + (.5f - s) * step, tt = t + (.5f - t) * step;
        vec3 ds, dt;
        surface.Tangents(ss, tt, ds, dt);
        float ls = length(ds), lt = length(dt);
        if (ls < small || lt < small) continue;
        vec3 n = cross(ds, dt);
        float len = length(n);
        if (len > 1e-4f * ls * lt) return n / len;  // not (nearly) parallel
    }
    return vec3(0, 0, 1);
}

// The largest distance of any of n points from the first.
float Extent(const vec3 *points, int n) {
    float e = 0;
    for (int i = 1; i < n; i++) e = std::max(e, length(points[i] - points[0]));
    return e;
}

// The grid of (res+1)^2 vertices and its quads and triangles, shared by both kinds of patch.
template <typename Surface>
void TessellateSurface(const Surface &surface, int res, std::vector<vec3> &points, std::vector<vec3> &normals,
                       std::vector<int3> *triangles, std::vector<int4> *quads) {
    res = res < 1 ? 1 : res;
    points.resize(size_t(res + 1) * (res + 1));
    normals.resize(points.size());
    for (int i = 0; i <= res; i++)
        for (int j = 0; j <= res; j++) {
            int k = i * (res + 1) + j;
            surface.Vertex(float(i) / res, float(j) / res, points[k], normals[k]);
        }
    if (triangles) triangles->clear();
    if (quads) quads->clear();
    for (int i = 0; i < res; i++)
        for (int j = 0; j < res; j++) {
            // counter-clockwise about ds x dt: (s0,t0), (s1,t0), (s1,t1), (s0,t1)
            int a = i * (res + 1) + j, b = a + res + 1, c = b + 1, d = a + 1;
            if (quads) quads->push_back(int4(a, b, c, d));
            if (triangles) {
                triangles->push_back(int3(a, b, c));
                triangles->push_back(int3(a, c, d));
            }
        }
}

}  // namespace

BezierPatch::BezierPatch(const vec3 pts[16]) {
    for (int k = 0; k < 16; k++) p[k / 4][k % 4] = pts[k];
}

vec3 BezierPatch::Point(float s, float t) const {
    vec3 spt[4];
    for (int j = 0; j < 4; j++) spt[j] = Bezier(p[0][j], p[1][j], p[2][j], p[3][j]).Point(s);
    return Bezier(spt[0], spt[1], spt[2], spt[3]).Point(t);
}

void BezierPatch::Coefficients(vec3 c[4][4]) const {
    // the book's SetCoeffs: the Bézier basis matrix, symmetric, so C = M G M^T = M G M
    const float m[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
    vec3 mg[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            mg[i][j] = vec3(0, 0, 0);
            for (int k = 0; k < 4; k++) mg[i][j] += m[i][k] * p[k][j];
        }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            c[i][j] = vec3(0, 0, 0);
            for (int k = 0; k < 4; k++) c[i][j] += mg[i][k] * m[k][j];
        }
}

vec3 BezierPatch::PointFromCoefficients(float s, float t) const {
    vec3 c[4][4];
    Coefficients(c);
    float sa[] = {s * s * s, s * s, s, 1}, ta[] = {t * t * t, t * t, t, 1};
    vec3 r(0, 0, 0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) r += sa[i] * ta[j] * c[i][j];
    return r;
}

void BezierPatch::Tangents(float s, float t, vec3 &ds, vec3 &dt) const {
    float bs[4], bt[4], es[4], et[4];
    Bernstein(s, bs), Bernstein(t, bt), BernsteinDerivative(s, es), BernsteinDerivative(t, et);
    ds = dt = vec3(0, 0, 0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            ds += es[i] * bt[j] * p[i][j];
            dt += bs[i] * et[j] * p[i][j];
        }
}

vec3 BezierPatch::Normal(float s, float t) const { return SurfaceNormal(*this, s, t, Extent(&p[0][0], 16)); }

void BezierPatch::Vertex(float s, float t, vec3 &point, vec3 &normal) const {
    point = Point(s, t);
    normal = Normal(s, t);
}

Bezier BezierPatch::Boundary(int side) const {
    switch (side) {
        case 0:
            return Bezier(p[0][0], p[1][0], p[2][0], p[3][0]);
        case 1:
            return Bezier(p[0][3], p[1][3], p[2][3], p[3][3]);
        case 2:
            return Bezier(p[0][0], p[0][1], p[0][2], p[0][3]);
        default:
            return Bezier(p[3][0], p[3][1], p[3][2], p[3][3]);
    }
}

void BezierPatch::Subdivide49(vec3 q[7][7]) const {
    // each of the 4 rows (fixed j, running in s) becomes 7 points, the middle one shared
    vec3 rows[7][4];
    for (int j = 0; j < 4; j++) {
        Bezier a, b;
        Bezier(p[0][j], p[1][j], p[2][j], p[3][j]).Subdivide(.5f, a, b);
        for (int i = 0; i < 4; i++) rows[i][j] = a.p[i];
        for (int i = 1; i < 4; i++) rows[3 + i][j] = b.p[i];
    }
    // then each of the 7 columns (fixed i, running in t)
    for (int i = 0; i < 7; i++) {
        Bezier a, b;
        Bezier(rows[i][0], rows[i][1], rows[i][2], rows[i][3]).Subdivide(.5f, a, b);
        for (int j = 0; j < 4; j++) q[i][j] = a.p[j];
        for (int j = 1; j < 4; j++) q[i][3 + j] = b.p[j];
    }
}

void BezierPatch::Subdivide(BezierPatch sub[4]) const {
    vec3 q[7][7];
    Subdivide49(q);
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++)
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) sub[a + 2 * b].p[i][j] = q[3 * a + i][3 * b + j];
}

void BezierPatch::Tessellate(int res, std::vector<vec3> &points, std::vector<vec3> &normals,
                             std::vector<int3> *triangles, std::vector<int4> *quads) const {
    TessellateSurface(*this, res, points, normals, triangles, quads);
}

// ---------------------------------------------------------------- Coons patch

CoonsPatch CoonsPatch::FromRing(const vec3 r[12]) {
    return CoonsPatch(Bezier(r[0], r[1], r[2], r[3]), Bezier(r[9], r[8], r[7], r[6]),
                      Bezier(r[0], r[11], r[10], r[9]), Bezier(r[3], r[4], r[5], r[6]));
}

bool CoonsPatch::Connected(float tolerance) const {
    return length(c[0].p[0] - c[2].p[0]) <= tolerance && length(c[0].p[3] - c[3].p[0]) <= tolerance &&
           length(c[1].p[0] - c[2].p[3]) <= tolerance && length(c[1].p[3] - c[3].p[3]) <= tolerance;
}

vec3 CoonsPatch::Point(float s, float t) const {
    vec3 p00 = c[0].p[0], p10 = c[0].p[3], p01 = c[1].p[0], p11 = c[1].p[3];
    vec3 ruledS = (1 - t) * c[0].Point(s) + t * c[1].Point(s);  // lines joining the t = 0 and t = 1 curves
    vec3 ruledT = (1 - s) * c[2].Point(t) + s * c[3].Point(t);  // lines joining the s = 0 and s = 1 curves
    vec3 bilinear = (1 - s) * (1 - t) * p00 + s * (1 - t) * p10 + (1 - s) * t * p01 + s * t * p11;
    return ruledS + ruledT - bilinear;
}

void CoonsPatch::Tangents(float s, float t, vec3 &ds, vec3 &dt) const {
    vec3 p00 = c[0].p[0], p10 = c[0].p[3], p01 = c[1].p[0], p11 = c[1].p[3];
    ds = (1 - t) * c[0].Velocity(s) + t * c[1].Velocity(s) - c[2].Point(t) + c[3].Point(t) -
         ((1 - t) * (p10 - p00) + t * (p11 - p01));
    dt = -c[0].Point(s) + c[1].Point(s) + (1 - s) * c[2].Velocity(t) + s * c[3].Velocity(t) -
         ((1 - s) * (p01 - p00) + s * (p11 - p10));
}

vec3 CoonsPatch::Normal(float s, float t) const {
    vec3 points[16];
    for (int k = 0; k < 16; k++) points[k] = c[k / 4].p[k % 4];
    return SurfaceNormal(*this, s, t, Extent(points, 16));
}

void CoonsPatch::Vertex(float s, float t, vec3 &point, vec3 &normal) const {
    point = Point(s, t);
    normal = Normal(s, t);
}

void CoonsPatch::Tessellate(int res, std::vector<vec3> &points, std::vector<vec3> &normals,
                            std::vector<int3> *triangles, std::vector<int4> *quads) const {
    TessellateSurface(*this, res, points, normals, triangles, quads);
}

// ---------------------------------------------------------------- .bpt files

bool ReadBezierPatches(const std::string &file, std::vector<BezierPatch> &patches, std::string *error) {
    std::ifstream in(file);
    int lineNumber = 0;
    std::string line;
    // The next line that is not blank, or false at the end of the file.
    auto next = [&]() {
        while (std::getline(in, line)) {
            lineNumber++;
            if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
        }
        return false;
    };
    auto fail = [&](const std::string &why) {
        if (error) *error = file + ":" + std::to_string(lineNumber) + ": " + why;
        return false;
    };
    if (!in) {
        if (error) *error = file + ": cannot open";
        return false;
    }
    if (!next()) return fail("empty file (expected the number of patches)");
    int count = 0;
    {
        std::istringstream ss(line);
        std::string rest;
        if (!(ss >> count) || count < 1 || (ss >> rest)) return fail("expected a positive number of patches");
    }
    std::vector<BezierPatch> read(count);
    for (int n = 0; n < count; n++) {
        if (!next())
            return fail("file ends after " + std::to_string(n) + " of " + std::to_string(count) + " patches");
        std::istringstream ss(line);
        int du = 0, dv = 0;
        if (!(ss >> du >> dv)) return fail("expected the degrees of patch " + std::to_string(n + 1));
        if (du != 3 || dv != 3)
            return fail("patch " + std::to_string(n + 1) + " has degrees " + std::to_string(du) + " " +
                        std::to_string(dv) + "; only bicubic (3 3) patches are read");
        for (int k = 0; k < 16; k++) {
            if (!next()) return fail("file ends within patch " + std::to_string(n + 1));
            std::istringstream ps(line);
            vec3 v;
            std::string rest;
            if (!(ps >> v.x >> v.y >> v.z) || (ps >> rest) || !std::isfinite(v.x) || !std::isfinite(v.y) ||
                !std::isfinite(v.z))
                return fail("expected a point \"x y z\" (point " + std::to_string(k + 1) + " of patch " +
                            std::to_string(n + 1) + ")");
            read[n].p[k / 4][k % 4] = v;
        }
    }
    patches.insert(patches.end(), read.begin(), read.end());
    return true;
}

// C = M G M for each of x, y, z; M is the Bezier basis matrix (symmetric, so M = MT).
void SetCoeffs(const vec3 ctrlPts[4][4], vec3 coeffs[4][4]) {
    mat4 m(vec4(-1, 3, -3, 1), vec4(3, -6, 3, 0), vec4(-3, 3, 0, 0), vec4(1, 0, 0, 0));
    for (int k = 0; k < 3; k++) {
        mat4 g;
        for (int i = 0; i < 16; i++) g[i / 4][i % 4] = ctrlPts[i / 4][i % 4][k];
        mat4 c = m * g * m;
        for (int i = 0; i < 16; i++) coeffs[i / 4][i % 4][k] = c[i / 4][i % 4];
    }
}

// Four curves in s, then one in t through their points.
vec3 PointFromCtrlPts(const vec3 ctrlPts[4][4], float s, float t) {
    vec3 spt[4];
    for (int i = 0; i < 4; i++)
        spt[i] = BezierPoint(s, ctrlPts[i][0], ctrlPts[i][1], ctrlPts[i][2], ctrlPts[i][3]);
    return BezierPoint(t, spt[0], spt[1], spt[2], spt[3]);
}

// Sum over i of t^(3-i) (s3 C[i][0] + s2 C[i][1] + s C[i][2] + C[i][3]).
vec3 PointFromCoeffs(const vec3 coeffs[4][4], float s, float t) {
    vec3 p;
    float s2 = s * s, s3 = s * s2, t2 = t * t, ta[] = {t * t2, t2, t, 1};
    for (int i = 0; i < 4; i++)
        p += ta[i] * (s3 * coeffs[i][0] + s2 * coeffs[i][1] + s * coeffs[i][2] + coeffs[i][3]);
    return p;
}

namespace book {

// Curves in s give the point and the t-tangent; curves in t give the s-tangent.
void BezierPatch(const vec3 ctrlPts[4][4], float s, float t, vec3 *point, vec3 *normal) {
    vec3 spts[4], tpts[4];
    for (int i = 0; i < 4; i++) {
        spts[i] = BezierPoint(s, ctrlPts[i][0], ctrlPts[i][1], ctrlPts[i][2], ctrlPts[i][3]);
        tpts[i] = BezierPoint(t, ctrlPts[0][i], ctrlPts[1][i], ctrlPts[2][i], ctrlPts[3][i]);
    }
    if (point) *point = BezierPoint(t, spts[0], spts[1], spts[2], spts[3]);
    if (normal) {
        vec3 tTan = BezierTangent(t, spts[0], spts[1], spts[2], spts[3]);
        vec3 sTan = BezierTangent(s, tpts[0], tpts[1], tpts[2], tpts[3]);
        *normal = normalize(cross(sTan, tTan));
    }
}

}  // namespace book

}  // namespace abinitio
