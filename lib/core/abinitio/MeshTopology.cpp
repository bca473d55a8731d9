// MeshTopology.cpp: edge counting, manifold test, adjacency, tangent axes and point welding. Edges are
// found by sorting 64-bit keys rather than with a map: one allocation, and fast for millions of edges.
#include "abinitio/MeshTopology.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace abinitio {

namespace {

// An edge as one sortable number: (from, to) for a directed edge.
inline uint64_t EdgeKey(int from, int to) { return uint64_t(uint32_t(from)) << 32 | uint32_t(to); }

// The same for an undirected edge: the smaller index first.
inline uint64_t UndirectedKey(int a, int b) { return a < b ? EdgeKey(a, b) : EdgeKey(b, a); }

// Number of distinct undirected edges.
size_t CountEdges(const std::vector<int3> &triangles) {
    std::vector<uint64_t> keys;
    keys.reserve(triangles.size() * 3);
    for (const int3 &t : triangles)
        for (int k = 0; k < 3; k++) keys.push_back(UndirectedKey(t[k], t[(k + 1) % 3]));
    std::sort(keys.begin(), keys.end());
    return size_t(std::unique(keys.begin(), keys.end()) - keys.begin());
}

// Union-find root with path halving.
int Root(std::vector<int> &parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

}  // namespace

// V - E + F.
int EulerCharacteristic(int nPoints, const std::vector<int3> &triangles) {
    return nPoints - int(CountEdges(triangles)) + int(triangles.size());
}

// Sum of the genera of the connected pieces of a closed orientable mesh, or -1.
int Genus(int nPoints, const std::vector<int3> &triangles) {
    if (triangles.empty() || !IsClosedManifold(triangles)) return -1;
    for (const int3 &t : triangles)
        for (int k = 0; k < 3; k++)
            if (t[k] < 0 || t[k] >= nPoints) return -1;
    // unused points would each add 1 to V - E + F and be a "piece" of their own: leave them out
    std::vector<int> parent(nPoints);
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<char> used(nPoints, 0);
    for (const int3 &t : triangles) {
        used[t.i1] = used[t.i2] = used[t.i3] = 1;
        parent[Root(parent, t.i2)] = Root(parent, t.i1);
        parent[Root(parent, t.i3)] = Root(parent, t.i1);
    }
    int v = 0, pieces = 0;
    for (int i = 0; i < nPoints; i++)
        if (used[i]) v++, pieces += Root(parent, i) == i;
    int chi = v - int(CountEdges(triangles)) + int(triangles.size());
    // each piece: chi_i = 2 - 2 g_i, so the sum of g_i is (2 * pieces - chi) / 2
    return (2 * pieces - chi) / 2;
}

// Every undirected edge exactly twice, once each way.
bool IsClosedManifold(const std::vector<int3> &triangles) {
    if (triangles.empty()) return false;
    std::vector<uint64_t> directed;
    directed.reserve(triangles.size() * 3);
    for (const int3 &t : triangles) {
        if (t.i1 == t.i2 || t.i2 == t.i3 || t.i3 == t.i1) return false;
        for (int k = 0; k < 3; k++) directed.push_back(EdgeKey(t[k], t[(k + 1) % 3]));
    }
    std::sort(directed.begin(), directed.end());
    // a repeated directed edge means two triangles disagree in orientation, or more than two share it
    if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
    for (uint64_t e : directed) {
        uint64_t reverse = e << 32 | e >> 32;
        if (!std::binary_search(directed.begin(), directed.end(), reverse)) return false;
    }
    return true;
}

// a, n_ab, b, n_bc, c, n_ca per triangle.
std::vector<int> TriangleAdjacency(const std::vector<int3> &triangles) {
    // every edge of every triangle, sorted so the triangles on one edge are neighbours in the list
    struct Side {
        uint64_t key;
        int triangle, edge, opposite;  // edge k runs from vertex k to vertex k+1
    };
    std::vector<Side> sides;
    sides.reserve(triangles.size() * 3);
    for (int t = 0; t < int(triangles.size()); t++)
        for (int k = 0; k < 3; k++) {
            const int3 &tri = triangles[t];
            sides.push_back({UndirectedKey(tri[k], tri[(k + 1) % 3]), t, k, tri[(k + 2) % 3]});
        }
    std::sort(sides.begin(), sides.end(), [](const Side &a, const Side &b) {
        return a.key != b.key ? a.key < b.key : a.triangle < b.triangle;
    });
    // start with each triangle's own opposite vertices (the boundary rule), then fill in neighbours
    std::vector<int> adjacency(triangles.size() * 6);
    for (size_t t = 0; t < triangles.size(); t++)
        for (int k = 0; k < 3; k++) {
            adjacency[6 * t + 2 * k] = triangles[t][k];
            adjacency[6 * t + 2 * k + 1] = triangles[t][(k + 2) % 3];
        }
    for (size_t b = 0, e; b < sides.size(); b = e) {
        for (e = b + 1; e < sides.size() && sides[e].key == sides[b].key;) e++;
        if (e - b < 2) continue;  // a boundary edge
        for (size_t i = b; i < e; i++) {
            const Side &s = sides[i];
            const Side &other = sides[i == b ? b + 1 : b];  // the first other triangle on this edge
            adjacency[6 * size_t(s.triangle) + 2 * s.edge + 1] = other.opposite;
        }
    }
    return adjacency;
}

// Per-vertex U/V axes from uv gradients, as in the book's SetAxes (sec 15.6).
void SetTangents(const std::vector<vec3> &points, const std::vector<vec2> &uvs,
                 const std::vector<int3> &triangles, std::vector<vec3> &uAxes, std::vector<vec3> &vAxes) {
    uAxes.assign(points.size(), vec3(0, 0, 0));
    vAxes.assign(points.size(), vec3(0, 0, 0));
    int n = int(std::min(points.size(), uvs.size()));
    for (const int3 &t : triangles) {
        if (t.i1 < 0 || t.i2 < 0 || t.i3 < 0 || t.i1 >= n || t.i2 >= n || t.i3 >= n) continue;
        // p - p1 = (u - u1) U + (v - v1) V at p2 and p3: two equations for the unknown U and V
        vec3 e1 = points[t.i2] - points[t.i1], e2 = points[t.i3] - points[t.i1];
        vec2 d1 = uvs[t.i2] - uvs[t.i1], d2 = uvs[t.i3] - uvs[t.i1];
        float det = d1.x * d2.y - d2.x * d1.y;
        if (det == 0 || !std::isfinite(det)) continue;  // the uvs do not span the triangle
        vec3 u = normalize((e1 * d2.y - e2 * d1.y) / det), v = normalize((e2 * d1.x - e1 * d2.x) / det);
        for (int k = 0; k < 3; k++) uAxes[t[k]] += u, vAxes[t[k]] += v;
    }
    for (size_t i = 0; i < points.size(); i++) uAxes[i] = normalize(uAxes[i]), vAxes[i] = normalize(vAxes[i]);
}

// Identical points onto one index, with an open-addressing hash table on the coordinates' bits.
int WeldPoints(const std::vector<vec3> &points, std::vector<int> &remap) {
    size_t capacity = 16;
    while (capacity < points.size() * 2) capacity *= 2;
    std::vector<int> table(capacity, -1), first;  // first[u]: the point that distinct point u came from
    remap.resize(points.size());
    auto bits = [](float f) { return std::bit_cast<uint32_t>(f + 0.f); };  // -0 + 0 is +0
    for (size_t i = 0; i < points.size(); i++) {
        const vec3 &p = points[i];
        uint64_t h = bits(p.x) * 0x9E3779B97F4A7C15ull;
        h ^= (h >> 29) + bits(p.y) * 0xBF58476D1CE4E5B9ull;
        h ^= (h >> 31) + bits(p.z) * 0x94D049BB133111EBull;
        h ^= h >> 32;
        for (size_t slot = h & (capacity - 1);; slot = (slot + 1) & (capacity - 1)) {
            int u = table[slot];
            if (u < 0) {
                table[slot] = remap[i] = int(first.size());
                first.push_back(int(i));
                break;
            }
            const vec3 &q = points[first[u]];
            if (bits(q.x) == bits(p.x) && bits(q.y) == bits(p.y) && bits(q.z) == bits(p.z)) {
                remap[i] = u;
                break;
            }
        }
    }
    return int(first.size());
}

// Triangles re-indexed through remap.
std::vector<int3> RemapTriangles(const std::vector<int3> &triangles, const std::vector<int> &remap) {
    std::vector<int3> out(triangles.size());
    for (size_t t = 0; t < triangles.size(); t++)
        for (int k = 0; k < 3; k++) out[t][k] = remap[triangles[t][k]];
    return out;
}

}  // namespace abinitio
