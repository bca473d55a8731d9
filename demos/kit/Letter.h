// Letter.h — the colourful letter of exercise 4.5 (book sections 4.4-4.5, figure 4-4), shared by
// the letter demos of chapters 4-7. A capital F: it has no symmetry, so a rotation, a mirror image
// and an upside-down view are all distinguishable from the original.
//
// Design on graph paper (units; the columns are not to scale), vertex ids at the corners:
//
//   y
//   5  9-----------8          triangles (all counter-clockwise):
//      |           |            0 (0,1,2)  stem, bottom
//   4  |  6--------7            1 (0,2,5)  stem, middle wedge
//      |  |                     2 (0,5,9)  stem, long left wedge
//   3  |  5-----4               3 (9,5,6)  stem, below the top bar
//      |  |     |               4 (9,6,8)  top bar, upper
//   2  |  2-----3               5 (6,7,8)  top bar, lower right
//      |  |                     6 (2,3,4)  middle bar, lower
//   1  |  |                     7 (2,4,5)  middle bar, upper
//      |  |
//   0  0--1                   Every triangle edge ends at vertices, never crossing one
//      0  1     3  4   x      (figure 4-5), so the interpolated colours have no seams.
#pragma once
#include <vector>

#include "abinitio/MeshBasics.h"
#include "abinitio/VecMat.h"

namespace abinitio::kit::letter {

// The outline's corners in graph-paper units (the letter is 4 wide and 5 tall).
inline const vec2 points[] = {{0, 0}, {1, 0}, {1, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 4}, {4, 4}, {4, 5}, {0, 5}};

// One distinct saturated colour per vertex; the top bar's tip (vertex 8) is pure blue and the
// foot (vertex 0) pure red, which makes the letter's orientation easy to see.
inline const vec3 colors[] = {{1, 0, 0},    // 0 red
                              {1, .5f, 0},  // 1 orange
                              {1, 1, 0},    // 2 yellow
                              {.5f, 1, 0},  // 3 chartreuse
                              {0, 1, 0},    // 4 green
                              {0, 1, 1},    // 5 cyan
                              {0, .5f, 1},  // 6 azure
                              {.5f, 0, 1},  // 7 violet
                              {0, 0, 1},    // 8 blue
                              {1, 0, 1}};   // 9 magenta

// Triangles as vertex ids, each counter-clockwise (see the design above).
inline const int3 triangles[] = {{0, 1, 2}, {0, 2, 5}, {0, 5, 9}, {9, 5, 6},
                                 {9, 6, 8}, {6, 7, 8}, {2, 3, 4}, {2, 4, 5}};

inline constexpr int nPoints = sizeof(points) / sizeof(points[0]);
inline constexpr int nTriangles = sizeof(triangles) / sizeof(triangles[0]);
static_assert(sizeof(colors) / sizeof(colors[0]) == nPoints, "one colour per point");

// The points centred on the origin and scaled so the taller extent spans [-scale, scale]
// (step 3 of exercise 4.5, via SetUnitSize of sec 10.2).
inline std::vector<vec2> UnitPoints(float scale = 1) {
    std::vector<vec2> p(points, points + nPoints);
    SetUnitSize(p, scale);
    return p;
}

// The outline: the triangle edges used by only one triangle (an inner edge is used by two).
inline std::vector<int2> OutlineEdges() {
    std::vector<int2> edges;
    for (const int3 &t : triangles)
        for (int2 e : {int2(t.i1, t.i2), int2(t.i2, t.i3), int2(t.i3, t.i1)}) {
            int uses = 0;
            for (const int3 &u : triangles)
                for (int2 f : {int2(u.i1, u.i2), int2(u.i2, u.i3), int2(u.i3, u.i1)})
                    uses += (f.i1 == e.i1 && f.i2 == e.i2) || (f.i1 == e.i2 && f.i2 == e.i1);
            if (uses == 1) edges.push_back(e);
        }
    return edges;
}

// What the rasterizer shows at p for the letter with corners at pts (any affine image of the
// design, mirrored or not): true inside a triangle, with the barycentric mix of its corners'
// colours in *color. A CPU reference against which tests check the pictures.
inline bool ColorAt(const std::vector<vec2> &pts, vec2 p, vec3 *color = nullptr) {
    for (const int3 &t : triangles) {
        vec2 a = pts[t.i1], b = pts[t.i2], c = pts[t.i3];
        float area = cross(b - a, c - a);
        if (area == 0) continue;
        float wa = cross(b - p, c - p) / area, wb = cross(c - p, a - p) / area, wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        if (color) *color = wa * colors[t.i1] + wb * colors[t.i2] + wc * colors[t.i3];
        return true;
    }
    return false;
}

}  // namespace abinitio::kit::letter
