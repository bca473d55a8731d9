// MeshTopology.h: what the connectivity of a triangle mesh says (sec 15.4 Euler characteristic and
// genus, the closed-manifold test behind back-face culling), neighbours for GL_TRIANGLES_ADJACENCY
// (ch. 20), and per-vertex U/V tangent axes for bump mapping (sec 15.6).
#pragma once
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio {

// V - E + F, with V = nPoints, E the number of distinct undirected edges and F the number of triangles.
// Note that an OBJ reader splits points along uv and normal seams; weld first (WeldPoints) to get the
// characteristic of the surface rather than of the vertex buffer.
int EulerCharacteristic(int nPoints, const std::vector<int3> &triangles);

// The genus of a closed orientable mesh, summed over its connected pieces: each piece has
// V - E + F = 2 - 2g. V counts only the points that triangles use. Returns -1 if the mesh is not a
// closed, consistently oriented manifold (IsClosedManifold), for which genus is not defined this way.
int Genus(int nPoints, const std::vector<int3> &triangles);

// True if every edge is shared by exactly two triangles that traverse it in opposite directions (so the
// mesh is closed and consistently oriented, and back faces may be culled, sec 15.4). A triangle with a
// repeated index makes it false. Only edges are checked: two cones touching at a vertex still pass.
bool IsClosedManifold(const std::vector<int3> &triangles);

// Six indices per triangle for glDrawElements(GL_TRIANGLES_ADJACENCY, ...): for triangle (a, b, c)
// they are a, n_ab, b, n_bc, c, n_ca, where n_xy is the vertex, opposite edge xy, of the other
// triangle on that edge. On a boundary edge (no other triangle) n_xy is the triangle's own opposite
// vertex (c for edge ab), so the geometry shader sees a valid index; it can detect the boundary as
// "the adjacent vertex equals the opposite one of this triangle". Where an edge has more than two
// triangles, the first other one in triangle order is used.
std::vector<int> TriangleAdjacency(const std::vector<int3> &triangles);

// Per-vertex U and V axes (sec 15.6): for each triangle, the unit directions in which u and v increase
// across it (from the triangle's points and uvs), summed at its three vertices and normalized, as the
// book's SetAxes does. Triangles whose uvs are degenerate (zero area in uv) add nothing; a vertex with
// no usable triangle gets zero axes.
void SetTangents(const std::vector<vec3> &points, const std::vector<vec2> &uvs,
                 const std::vector<int3> &triangles, std::vector<vec3> &uAxes, std::vector<vec3> &vAxes);

// Maps points with identical coordinates (0 and -0 equal) onto one: remap[i] is point i's index among the
// distinct points, in first-seen order; returns how many distinct points there are. Use it as
// triangles[t][k] = remap[triangles[t][k]] to study the surface of a mesh that was split along seams.
int WeldPoints(const std::vector<vec3> &points, std::vector<int> &remap);

// The triangles with their indices passed through remap (WeldPoints).
std::vector<int3> RemapTriangles(const std::vector<int3> &triangles, const std::vector<int> &remap);

}  // namespace abinitio
