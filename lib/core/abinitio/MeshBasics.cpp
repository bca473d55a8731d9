// MeshBasics.cpp: normals, unit sizing, half-face reflection, creases and the face data parser.
#include "abinitio/MeshBasics.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <utility>

namespace abinitio {

namespace {

// The cross product whose length is twice the triangle's area and which faces a viewer who sees
// the points counter-clockwise: cross(p2-p1, p3-p2), as sec 10.2 states.
vec3 AreaNormal(const vec3 &p1, const vec3 &p2, const vec3 &p3) { return cross(p2 - p1, p3 - p2); }

// An undirected edge as an ordered pair, so both directions compare equal.
std::pair<int, int> EdgeKey(int a, int b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }

// Union-find root with path halving (for grouping the triangles around a vertex into fans).
int Root(std::vector<int> &parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

// Splits a line into whitespace-separated words.
std::vector<std::string> Words(const std::string &line) {
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    return words;
}

// Parses a whole word as a finite float.
bool ParseFloat(const std::string &s, float &value) {
    char *end = nullptr;
    errno = 0;
    value = std::strtof(s.c_str(), &end);
    return end != s.c_str() && *end == '\0' && errno == 0 && std::isfinite(value);
}

// Parses a whole word as a non-negative int.
bool ParseIndex(const std::string &s, int &value) {
    char *end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || errno != 0 || v < 0 || v > INT_MAX) return false;
    value = int(v);
    return true;
}

// Sets *error (if wanted) to "line N: message" and returns false, for ReadFaceData.
bool Fail(std::string *error, int line, const std::string &message) {
    if (error) *error = "line " + std::to_string(line) + ": " + message;
    return false;
}

}  // namespace

// Unit triangle normal, zero when degenerate.
vec3 TriangleNormal(const vec3 &p1, const vec3 &p2, const vec3 &p3) {
    return normalize(AreaNormal(p1, p2, p3));
}

// Area-weighted average of the surrounding triangle normals, per point.
void SetVertexNormals(const std::vector<vec3> &points, const std::vector<int3> &triangles,
                      std::vector<vec3> &normals) {
    normals.assign(points.size(), vec3(0, 0, 0));
    int n = int(points.size());
    for (const int3 &t : triangles) {
        if (t.i1 < 0 || t.i2 < 0 || t.i3 < 0 || t.i1 >= n || t.i2 >= n || t.i3 >= n) continue;
        // not normalized: larger triangles say more about the surface than slivers do
        vec3 a = AreaNormal(points[t.i1], points[t.i2], points[t.i3]);
        for (int k = 0; k < 3; k++) normals[t[k]] = normals[t[k]] + a;
    }
    for (vec3 &v : normals) v = normalize(v);  // VecMat's normalize leaves a zero vector zero
}

// Area-weighted average of the surrounding triangle normals, per distinct position.
void SetVertexNormalsByPosition(const std::vector<vec3> &points, const std::vector<int3> &triangles,
                                std::vector<vec3> &normals) {
    // the bits of each coordinate, +0 added so that -0 and +0 are one position
    auto key = [](const vec3 &p) {
        std::array<uint32_t, 3> k;
        for (int i = 0; i < 3; i++) {
            float f = p[i] + 0.0f;
            std::memcpy(&k[i], &f, sizeof(f));
        }
        return k;
    };
    std::map<std::array<uint32_t, 3>, int> groupOf;
    std::vector<int> group(points.size());
    for (size_t i = 0; i < points.size(); i++)
        group[i] = groupOf.emplace(key(points[i]), int(groupOf.size())).first->second;
    std::vector<vec3> sums(groupOf.size(), vec3(0, 0, 0));
    int n = int(points.size());
    for (const int3 &t : triangles) {
        if (t.i1 < 0 || t.i2 < 0 || t.i3 < 0 || t.i1 >= n || t.i2 >= n || t.i3 >= n) continue;
        vec3 a = AreaNormal(points[t.i1], points[t.i2], points[t.i3]);
        for (int k = 0; k < 3; k++) sums[group[t[k]]] = sums[group[t[k]]] + a;
    }
    for (vec3 &s : sums) s = normalize(s);
    normals.resize(points.size());
    for (size_t i = 0; i < points.size(); i++) normals[i] = sums[group[i]];
}

namespace {

// SetUnitSize for coordinates near the float limit (about 3.4e38), whose sum or difference overflows
// float: the centre and scale are found in double. Kept apart so that ordinary meshes keep their
// float results bit for bit. dim floats per point.
template <class V>
void UnitSizeInDouble(V *points, int dim, size_t count, const V &mn, const V &mx, float scale) {
    double center[3], maxRange = 0;
    for (int k = 0; k < dim; k++) {
        center[k] = (double(mn[k]) + double(mx[k])) / 2;
        maxRange = std::max(maxRange, double(mx[k]) - double(mn[k]));
    }
    double s = maxRange > 0 ? 2 * double(scale) / maxRange : 1;
    for (size_t i = 0; i < count; i++)
        for (int k = 0; k < dim; k++) points[i][k] = float((double(points[i][k]) - center[k]) * s);
}

// True if every coordinate is finite.
template <class V>
bool Finite(const V &v) {
    for (int k = 0; k < int(sizeof(V) / sizeof(float)); k++)
        if (!std::isfinite(v[k])) return false;
    return true;
}

}  // namespace

// Bounding box centred on the origin, largest extent scaled to 2*scale (3D).
void SetUnitSize(std::vector<vec3> &points, float scale) {
    if (points.empty()) return;
    vec3 mn(FLT_MAX, FLT_MAX, FLT_MAX), mx(-FLT_MAX, -FLT_MAX, -FLT_MAX);
    for (const vec3 &p : points)
        for (int k = 0; k < 3; k++) {
            mn[k] = std::min(mn[k], p[k]);
            mx[k] = std::max(mx[k], p[k]);
        }
    vec3 center = (mn + mx) * 0.5f, range = mx - mn;
    float maxRange = std::max(range.x, std::max(range.y, range.z));
    if (!std::isfinite(maxRange) || !Finite(center)) {
        UnitSizeInDouble(points.data(), 3, points.size(), mn, mx, scale);
        return;
    }
    // a single point (or all points equal) can only be centred
    float s = maxRange > 0 ? 2 * scale / maxRange : 1;
    for (vec3 &p : points) p = (p - center) * s;
}

// Bounding box centred on the origin, largest extent scaled to 2*scale (2D).
void SetUnitSize(std::vector<vec2> &points, float scale) {
    if (points.empty()) return;
    vec2 mn(FLT_MAX, FLT_MAX), mx(-FLT_MAX, -FLT_MAX);
    for (const vec2 &p : points)
        for (int k = 0; k < 2; k++) {
            mn[k] = std::min(mn[k], p[k]);
            mx[k] = std::max(mx[k], p[k]);
        }
    vec2 center = (mn + mx) * 0.5f, range = mx - mn;
    float maxRange = std::max(range.x, range.y);
    if (!std::isfinite(maxRange) || !Finite(center)) {
        UnitSizeInDouble(points.data(), 2, points.size(), mn, mx, scale);
        return;
    }
    float s = maxRange > 0 ? 2 * scale / maxRange : 1;
    for (vec2 &p : points) p = (p - center) * s;
}

// Mirror a half mesh about x = midX, sharing the mid-line points.
void ReflectHalf(std::vector<vec3> &points, std::vector<int3> &triangles, float midX, float eps,
                 std::vector<int2> *creases) {
    int n = int(points.size());
    std::vector<int> mirror(n);  // index of each point's reflection
    for (int i = 0; i < n; i++) {
        vec3 &p = points[i];
        if (std::fabs(p.x - midX) < eps) {
            // exactly on the plane, so the normals of the two halves cancel in x there
            p.x = midX;
            mirror[i] = i;
        } else {
            mirror[i] = int(points.size());
            points.push_back(vec3(2 * midX - p.x, p.y, p.z));
        }
    }
    size_t nTriangles = triangles.size();
    for (size_t i = 0; i < nTriangles; i++) {
        int3 t = triangles[i];
        if (t.i1 < 0 || t.i2 < 0 || t.i3 < 0 || t.i1 >= n || t.i2 >= n || t.i3 >= n) continue;
        if (mirror[t.i1] == t.i1 && mirror[t.i2] == t.i2 && mirror[t.i3] == t.i3) continue;
        // reflection flips handedness, so reverse the order to keep the winding consistent
        triangles.push_back(int3(mirror[t.i1], mirror[t.i3], mirror[t.i2]));
    }
    if (creases) {
        size_t nCreases = creases->size();
        for (size_t i = 0; i < nCreases; i++) {
            int2 e = (*creases)[i];
            if (e.i1 < 0 || e.i2 < 0 || e.i1 >= n || e.i2 >= n) continue;
            int2 m(mirror[e.i1], mirror[e.i2]);
            if (m.i1 != e.i1 || m.i2 != e.i2) creases->push_back(m);
        }
    }
}

// Duplicate crease points once per extra fan of triangles around them.
void SplitCreases(std::vector<vec3> &points, std::vector<int3> &triangles,
                  const std::vector<int2> &creaseEdges) {
    int n = int(points.size());
    std::set<std::pair<int, int>> crease;
    std::set<int> creasePoints;
    for (const int2 &e : creaseEdges) {
        if (e.i1 < 0 || e.i2 < 0 || e.i1 >= n || e.i2 >= n || e.i1 == e.i2) continue;
        crease.insert(EdgeKey(e.i1, e.i2));
        creasePoints.insert(e.i1);
        creasePoints.insert(e.i2);
    }
    // triangles around each point, as (triangle, corner)
    std::vector<std::vector<std::pair<int, int>>> around(n);
    for (int t = 0; t < int(triangles.size()); t++)
        for (int k = 0; k < 3; k++) {
            int v = triangles[t][k];
            if (v >= 0 && v < n) around[v].push_back({t, k});
        }
    // Decide every re-pointing from the original connectivity, then apply, so the order in which
    // points are split cannot change the result.
    std::vector<std::pair<std::pair<int, int>, int>> repoint;  // ((triangle, corner), new index)
    for (int v : creasePoints) {
        const auto &fan = around[v];
        std::vector<int> parent(fan.size());
        std::iota(parent.begin(), parent.end(), 0);
        // triangles around v that share a non-crease edge (v, w) are in the same fan
        std::map<int, int> firstWith;  // w -> a triangle (in fan) with edge (v, w)
        for (int i = 0; i < int(fan.size()); i++) {
            const int3 &t = triangles[fan[i].first];
            int k = fan[i].second;
            for (int w : {t[(k + 1) % 3], t[(k + 2) % 3]}) {
                if (crease.count(EdgeKey(v, w))) continue;
                auto it = firstWith.find(w);
                if (it == firstWith.end())
                    firstWith[w] = i;
                else
                    parent[Root(parent, i)] = Root(parent, it->second);
            }
        }
        // the fan of the first triangle keeps v; each other fan gets its own copy
        std::map<int, int> fanIndex;  // root -> point index
        for (int i = 0; i < int(fan.size()); i++) {
            int r = Root(parent, i);
            if (!fanIndex.count(r)) {
                int index = v;
                if (!fanIndex.empty()) {
                    index = int(points.size());
                    points.push_back(vec3(points[v]));
                }
                fanIndex[r] = index;
            }
            if (fanIndex[r] != v) repoint.push_back({fan[i], fanIndex[r]});
        }
    }
    for (const auto &r : repoint) triangles[r.first.first][r.first.second] = r.second;
}

// No directed edge twice means consistent winding (and at most two triangles an edge).
bool ConsistentlyOriented(const std::vector<int3> &triangles) {
    std::set<std::pair<int, int>> directed;
    for (const int3 &t : triangles) {
        if (t.i1 == t.i2 || t.i2 == t.i3 || t.i3 == t.i1) return false;
        for (int k = 0; k < 3; k++)
            if (!directed.insert({t[k], t[(k + 1) % 3]}).second) return false;
    }
    return true;
}

namespace {

// The body of ReadFaceData; on failure the outputs may hold a partial result.
bool ParseFaceData(const std::string &text, std::vector<vec3> &points, std::vector<int3> &triangles,
                   std::vector<int2> &creases, std::string *error) {
    // indices are checked once all points are known; remember where each came from
    std::vector<int> triangleLines, creaseLines;
    std::istringstream in(text);
    std::string line;
    for (int lineNumber = 1; std::getline(in, line); lineNumber++) {
        line = line.substr(0, line.find('#'));
        std::vector<std::string> w = Words(line);
        if (w.empty()) continue;
        const std::string &kind = w[0];
        size_t need = kind == "v" || kind == "t" ? 4 : kind == "c" ? 3 : 0;
        if (need == 0) return Fail(error, lineNumber, "unknown record '" + kind + "' (expected v, t or c)");
        if (w.size() != need)
            return Fail(error, lineNumber,
                        "'" + kind + "' needs " + std::to_string(need - 1) + " numbers, got " +
                            std::to_string(w.size() - 1));
        if (kind == "v") {
            vec3 p;
            for (int k = 0; k < 3; k++)
                if (!ParseFloat(w[k + 1], p[k]))
                    return Fail(error, lineNumber, "bad number '" + w[k + 1] + "'");
            points.push_back(p);
            continue;
        }
        int idx[3] = {0, 0, 0};
        for (size_t k = 1; k < need; k++)
            if (!ParseIndex(w[k], idx[k - 1])) return Fail(error, lineNumber, "bad index '" + w[k] + "'");
        if (kind == "t") {
            if (idx[0] == idx[1] || idx[1] == idx[2] || idx[2] == idx[0])
                return Fail(error, lineNumber, "triangle repeats a vertex");
            triangles.push_back(int3(idx[0], idx[1], idx[2]));
            triangleLines.push_back(lineNumber);
        } else {
            if (idx[0] == idx[1]) return Fail(error, lineNumber, "crease edge repeats a vertex");
            creases.push_back(int2(idx[0], idx[1]));
            creaseLines.push_back(lineNumber);
        }
    }
    int n = int(points.size());
    for (size_t i = 0; i < triangles.size(); i++)
        for (int k = 0; k < 3; k++)
            if (triangles[i][k] >= n)
                return Fail(error, triangleLines[i],
                            "index " + std::to_string(triangles[i][k]) + " out of range (" +
                                std::to_string(n) + " vertices)");
    for (size_t i = 0; i < creases.size(); i++)
        for (int k = 0; k < 2; k++)
            if (creases[i][k] >= n)
                return Fail(error, creaseLines[i],
                            "index " + std::to_string(creases[i][k]) + " out of range (" + std::to_string(n) +
                                " vertices)");
    return true;
}

}  // namespace

// Parse "v x y z", "t i j k" and "c i j" lines, with '#' comments; nothing is kept on failure.
bool ReadFaceData(const std::string &text, std::vector<vec3> &points, std::vector<int3> &triangles,
                  std::vector<int2> &creases, std::string *error) {
    points.clear();
    triangles.clear();
    creases.clear();
    if (ParseFaceData(text, points, triangles, creases, error)) return true;
    points.clear();
    triangles.clear();
    creases.clear();
    return false;
}

}  // namespace abinitio
