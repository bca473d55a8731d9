// MeshBasics.h: the book's small mesh utilities (chapters 4-10): normals, unit sizing, reflecting a
// digitized half face into a full one, sharp creases, and the parser for demos/data/face.txt.
#pragma once
#include <string>
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio {

// Unit normal of triangle (p1, p2, p3): toward the viewer when the points appear counter-clockwise
// (right-handed cross product, sec 10.2); zero for a degenerate triangle.
vec3 TriangleNormal(const vec3 &p1, const vec3 &p2, const vec3 &p3);

// One normal per point: the average of the normals of the triangles around it, weighted by triangle
// area (the unnormalized cross products are summed), then made unit length. A point used by no
// triangle, or whose triangles cancel, gets a zero normal rather than NaN.
void SetVertexNormals(const std::vector<vec3> &points, const std::vector<int3> &triangles,
                      std::vector<vec3> &normals);

// SetVertexNormals for a mesh whose points were split only for their attributes (an OBJ reader makes
// one vertex per (position, uv) pair, so a texture seam duplicates its points): the triangle normals
// are summed per distinct position (compared exactly, with -0 equal to +0) and every vertex at that
// position gets the same unit normal. The seam then neither shades as a crease nor, when displaced
// along the normals, opens a crack. Use SetVertexNormals where duplicates are meant as creases.
void SetVertexNormalsByPosition(const std::vector<vec3> &points, const std::vector<int3> &triangles,
                                std::vector<vec3> &normals);

// Centres the bounding box on the origin and scales uniformly so the largest extent spans
// [-scale, scale] (sec 10.2 "Scale and Offset"; sec 4.5 uses it for a 2D letter).
void SetUnitSize(std::vector<vec3> &points, float scale = 1);
void SetUnitSize(std::vector<vec2> &points, float scale = 1);

// Mirrors a half mesh about the plane x = midX into a full, symmetric mesh (sec 10.2 bonus).
// Points within eps of the mid-line are snapped onto it and shared by both halves (duplicating
// them would leave a crease, figure 10-10); the others are appended reflected, and the mirrored
// triangles have reversed winding so the whole mesh stays consistently oriented. Triangles lying
// entirely on the mid-line are not mirrored (they would coincide with themselves). If creases is
// given, the mirrored copies of its edges are appended too.
void ReflectHalf(std::vector<vec3> &points, std::vector<int3> &triangles, float midX, float eps = 1e-4f,
                 std::vector<int2> *creases = nullptr);

// Makes the given edges sharp (sec 10.2 "A Challenging Bonus"). For each point on a crease edge its
// triangles are grouped into fans: triangles sharing a non-crease edge through the point belong to
// the same fan. The first fan keeps the point; each further fan gets an appended copy of it, and
// that fan's triangles are re-pointed to the copy. SetVertexNormals then gives separate normals on
// each side of a crease and smooth ones elsewhere. A crease that ends inside the mesh leaves its
// end point with one fan, so the crease fades out there.
void SplitCreases(std::vector<vec3> &points, std::vector<int3> &triangles,
                  const std::vector<int2> &creaseEdges);

// True if no directed edge is used twice: every interior edge is traversed once in each direction,
// as it is when all triangles are wound the same way (and no edge has more than two triangles).
// Triangles with a repeated index also make it false.
bool ConsistentlyOriented(const std::vector<int3> &triangles);

// Parses the face data format of demos/data/face.txt: '#' starts a comment, and each other
// non-blank line is "v x y z" (a point; indices count from 0 in order), "t i j k" (a triangle) or
// "c i j" (a crease edge). On a malformed line or an index out of range, returns false and sets
// *error to "line N: problem", leaving the outputs empty.
bool ReadFaceData(const std::string &text, std::vector<vec3> &points, std::vector<int3> &triangles,
                  std::vector<int2> &creases, std::string *error = nullptr);

}  // namespace abinitio
