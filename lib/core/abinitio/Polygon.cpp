#include "abinitio/Polygon.h"

#include <algorithm>
#include <cmath>

namespace abinitio {

namespace {

struct Point2 {
    double x, y;
};

// Twice the signed area of triangle (a, b, c): positive when a, b, c turn counter-clockwise.
double Cross(const Point2 &a, const Point2 &b, const Point2 &c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The fan (0,i,i+1) of the corners.
std::vector<int3> Fan(const std::vector<int> &corners) {
    std::vector<int3> triangles;
    for (size_t i = 1; i + 1 < corners.size(); i++)
        triangles.push_back(int3(corners[0], corners[i], corners[i + 1]));
    return triangles;
}

// The polygon's unit Newell normal and its extent (the largest coordinate difference from corner 0);
// false when the normal is (numerically) zero: collinear or coincident corners, or non-finite ones.
bool NewellNormal(const std::vector<vec3> &points, const std::vector<int> &corners, double normal[3],
                  double &extent) {
    size_t n = corners.size();
    double nx = 0, ny = 0, nz = 0;
    extent = 0;
    const vec3 &o = points[corners[0]];
    for (size_t i = 0; i < n; i++) {
        const vec3 &p = points[corners[i]], &q = points[corners[(i + 1) % n]];
        nx += (double(p.y) - q.y) * (double(p.z) + q.z);
        ny += (double(p.z) - q.z) * (double(p.x) + q.x);
        nz += (double(p.x) - q.x) * (double(p.y) + q.y);
        extent = std::max(
            {extent, std::abs(double(p.x) - o.x), std::abs(double(p.y) - o.y), std::abs(double(p.z) - o.z)});
    }
    double length = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(length > 1e-12 * extent * extent) || !std::isfinite(length)) return false;
    normal[0] = nx / length, normal[1] = ny / length, normal[2] = nz / length;
    return true;
}

// Whether every corner turns counter-clockwise about the normal by more than eps (twice the area
// of the triangle it makes with its neighbours, seen along the normal), without allocating.
bool StrictlyConvex(const std::vector<vec3> &points, const std::vector<int> &corners, const double normal[3],
                    double eps) {
    size_t n = corners.size();
    for (size_t i = 0; i < n; i++) {
        const vec3 &a = points[corners[(i + n - 1) % n]], &b = points[corners[i]],
                   &c = points[corners[(i + 1) % n]];
        double ux = double(b.x) - a.x, uy = double(b.y) - a.y, uz = double(b.z) - a.z;
        double vx = double(c.x) - b.x, vy = double(c.y) - b.y, vz = double(c.z) - b.z;
        double turn = (uy * vz - uz * vy) * normal[0] + (uz * vx - ux * vz) * normal[1] +
                      (ux * vy - uy * vx) * normal[2];
        if (!(turn > eps)) return false;
    }
    return true;
}

// The corners projected onto the plane of the unit normal, in double, relative to the first corner;
// counter-clockwise when the polygon winds counter-clockwise about its normal.
std::vector<Point2> ProjectToPlane(const std::vector<vec3> &points, const std::vector<int> &corners,
                                   const double normal[3]) {
    double nx = normal[0], ny = normal[1], nz = normal[2];
    // u perpendicular to the normal, v = normal x u, so (u, v, normal) is right-handed
    double ux = 0, uy = 0, uz = 0;
    if (std::abs(nx) < 0.9)
        uy = nz, uz = -ny;  // normal x (1,0,0)
    else
        ux = -nz, uz = nx;  // normal x (0,1,0)
    double ul = std::sqrt(ux * ux + uy * uy + uz * uz);
    ux /= ul, uy /= ul, uz /= ul;
    double vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
    std::vector<Point2> out(corners.size());
    const vec3 &o = points[corners[0]];
    for (size_t i = 0; i < corners.size(); i++) {
        const vec3 &p = points[corners[i]];
        double dx = double(p.x) - o.x, dy = double(p.y) - o.y, dz = double(p.z) - o.z;
        out[i] = {dx * ux + dy * uy + dz * uz, dx * vx + dy * vy + dz * vz};
    }
    return out;
}

// Ear clipping over a ring of projected corners (a doubly linked list, so cutting a corner is O(1)).
class EarClipper {
public:
    EarClipper(const std::vector<Point2> &p, double eps) : p(p), eps(eps), prev(p.size()), next(p.size()) {
        int n = int(p.size());
        for (int i = 0; i < n; i++) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
        turn.resize(n);
        for (int i = 0; i < n; i++) {
            turn[i] = Turn(i);
            if (turn[i] <= eps) notConvex.push_back(i);
        }
    }

    // How many corners do not turn strictly counter-clockwise (reflex or collinear ones).
    size_t NotConvexCount() const { return notConvex.size(); }

    // Cuts ears until one triangle is left; the triangles are (prev, ear, next) in ring indices. Empty
    // when that would take more than maxWork corner tests: a ring with few ears (self-intersecting,
    // or corners repeated) may need a scan of the whole ring per cut, each corner tested against every
    // reflex one.
    std::vector<int3> Run(double maxWork) {
        std::vector<int3> triangles;
        int remaining = int(p.size()), i = 0;
        double work = 0;
        while (remaining > 3) {
            int ear = -1;
            for (int k = 0, j = i; k < remaining; k++, j = next[j]) {
                work += double(notConvex.size()) + 1;
                if (work > maxWork) return {};
                if (IsEar(j)) {
                    ear = j;
                    break;
                }
            }
            if (ear < 0) ear = MostConvex(i);  // no true ear: a self-intersecting or degenerate ring
            triangles.push_back(int3(prev[ear], ear, next[ear]));
            i = Cut(ear);
            remaining--;
        }
        triangles.push_back(int3(prev[i], i, next[i]));
        return triangles;
    }

private:
    const std::vector<Point2> &p;
    double eps;
    std::vector<int> prev, next, notConvex;
    std::vector<double> turn;  // Cross(prev, i, next), kept up to date for the ring's corners
    std::vector<bool> cut = std::vector<bool>(p.size(), false);

    double Turn(int i) const { return Cross(p[prev[i]], p[i], p[next[i]]); }

    // Whether two corners lie at the same place (a keyhole's bridge visits its ends twice).
    bool Same(int a, int b) const { return p[a].x == p[b].x && p[a].y == p[b].y; }

    // Whether corner i is an ear: convex, and no other corner of the ring inside or on its triangle.
    // Only corners that are not convex can be inside (those of a hole, joined by a bridge, included).
    bool IsEar(int i) const {
        if (turn[i] <= eps) return false;
        int a = prev[i], c = next[i];
        for (int j : notConvex) {
            if (cut[j] || j == a || j == i || j == c || turn[j] > eps) continue;
            if (Same(j, a) || Same(j, i) || Same(j, c)) continue;
            if (Cross(p[a], p[i], p[j]) >= -eps && Cross(p[i], p[c], p[j]) >= -eps &&
                Cross(p[c], p[a], p[j]) >= -eps)
                return false;
        }
        return true;
    }

    // The corner with the largest counter-clockwise turn, starting the search at i.
    int MostConvex(int i) const {
        int best = i;
        for (int j = next[i]; j != i; j = next[j])
            if (turn[j] > turn[best]) best = j;
        return best;
    }

    // Removes corner i from the ring, updates its neighbours' turns and returns the next corner.
    int Cut(int i) {
        int a = prev[i], c = next[i];
        next[a] = c, prev[c] = a, cut[i] = true;
        turn[a] = Turn(a), turn[c] = Turn(c);
        // a neighbour that became reflex (possible only in a self-intersecting ring) must be tested
        if (turn[a] <= eps) notConvex.push_back(a);
        if (turn[c] <= eps) notConvex.push_back(c);
        return c;
    }
};

}  // namespace

std::vector<int3> TriangulatePolygon(const std::vector<vec3> &points, const std::vector<int> &corners) {
    size_t n = corners.size();
    if (n < 3) return {};
    if (n == 3) return {int3(corners[0], corners[1], corners[2])};
    double normal[3], extent;
    if (!NewellNormal(points, corners, normal, extent)) return Fan(corners);
    double eps = 1e-12 * extent * extent;
    if (StrictlyConvex(points, corners, normal, eps)) return Fan(corners);  // the common case, quickly
    std::vector<Point2> flat = ProjectToPlane(points, corners, normal);
    EarClipper clipper(flat, eps);
    size_t reflex = clipper.NotConvexCount();
    if (reflex == 0 || double(n) * double(reflex) > kMaxEarClippingWork) return Fan(corners);
    std::vector<int3> triangles = clipper.Run(kMaxEarClippingWork);
    if (triangles.empty()) return Fan(corners);
    for (int3 &t : triangles) t = int3(corners[t.i1], corners[t.i2], corners[t.i3]);
    return triangles;
}

}  // namespace abinitio
