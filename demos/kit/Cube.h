// Cube.h — the colourful cube of exercise 7.6 (book sections 7.6, 8.3 and 9.2), shared by the cube
// demos of chapters 7-9: eight corners with one colour each, six quad faces and their twelve
// triangles (no GL_QUADS in the core profile), and the 24-vertex faceted version of sec. 9.2 in
// which every corner is repeated once per face, each copy carrying that face's normal.
#pragma once
#include <vector>

#include "abinitio/MeshBasics.h"
#include "abinitio/VecMat.h"

namespace abinitio::kit::cube {

// The 8 corners, the book's {l,b,n}, {l,b,f}, ... with left, bottom, near = -1 and right, top,
// far = 1: the cube spans [-1, 1] on every axis, and corner i has x from bit 2, y from bit 1 and
// z from bit 0 of i.
inline const vec3 points[] = {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, -1}, {-1, 1, 1},
                              {1, -1, -1},  {1, -1, 1},  {1, 1, -1},  {1, 1, 1}};

// One colour per corner, the book's: every corner of the RGB cube appears once.
inline const vec3 colors[] = {{0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 0, 0},
                              {1, 0, 1}, {1, 1, 0}, {0, 0, 0}, {1, 1, 1}};

// The 6 faces as corner ids, in order around each face: x = -1, x = 1, y = -1, y = 1, z = -1, z = 1
// (z = 1 faces the eye when the cube sits unrotated down the -z axis).
inline const int4 faces[] = {{1, 3, 2, 0}, {6, 7, 5, 4}, {4, 5, 1, 0},
                             {3, 7, 6, 2}, {2, 6, 4, 0}, {5, 7, 3, 1}};

// The same faces as 12 triangles, two per face as a fan from its first corner (sec. 7.6).
inline const int3 triangles[] = {{1, 3, 2}, {1, 2, 0}, {6, 7, 5}, {6, 5, 4}, {4, 5, 1}, {4, 1, 0},
                                 {3, 7, 6}, {3, 6, 2}, {2, 6, 4}, {2, 4, 0}, {5, 7, 3}, {5, 3, 1}};

inline constexpr int nPoints = 8, nFaces = 6, nTriangles = 12;

// A vertex of the faceted cube (sec. 9.2): location, the corner's colour, and the face's normal.
struct Vertex {
    vec3 point, color, normal;
};

// The 24 faceted vertices, 4 per face in the order of faces[], each with the face's outward unit
// normal. (The book's cross(p3-p2, p2-p1) points inward; with two-sided lighting it makes no
// difference, but outward normals are right for one-sided shading and culling too.)
inline std::vector<Vertex> FacetedVertices() {
    std::vector<Vertex> vertices;
    for (const int4 &face : faces) {
        vec3 normal = TriangleNormal(points[face[0]], points[face[1]], points[face[2]]);
        vec3 centre = (points[face[0]] + points[face[2]]) * .5f;
        if (dot(normal, centre) < 0) normal = -normal;  // the cube is centred on the origin
        for (int k = 0; k < 4; k++) vertices.push_back({points[face[k]], colors[face[k]], normal});
    }
    return vertices;
}

// Two triangles per face into FacetedVertices(). Both end at the face's first vertex, so with the
// `flat` qualifier (GL's default provoking vertex is the last) a whole face takes one colour.
inline std::vector<int3> FacetedTriangles() {
    std::vector<int3> tris;
    for (int i = 0; i < nFaces; i++) {
        int v = 4 * i;
        tris.push_back({v + 1, v + 2, v});
        tris.push_back({v + 2, v + 3, v});
    }
    return tris;
}

}  // namespace abinitio::kit::cube
