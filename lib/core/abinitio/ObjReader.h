// ObjReader.h: the OBJ reader behind ReadAsciiObj (MeshIO.h), with the size of the pieces it reads the
// file in exposed so tests can put piece boundaries everywhere. Internal to lib/core.
#pragma once
#include <cstddef>

#include "abinitio/MeshIO.h"

namespace abinitio {

// ReadAsciiObj reads the file in pieces of this many bytes, each parsed as it arrives (a line longer
// than a piece grows the piece): memory holds a piece of the text, never the whole file, and a piece
// stays in the processor's cache while it is parsed.
constexpr size_t kObjPieceBytes = 256u << 10;

// ReadAsciiObj (see MeshIO.h for the rules and messages), reading pieces of pieceBytes (>= 1).
bool ReadObjInPieces(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
                     std::vector<vec3> *normals, std::vector<vec2> *uvs, std::string *error, ObjInfo *info,
                     size_t pieceBytes);

// Appends the triangles of one polygon of n > 3 corners: vertices[i] is corner i's output vertex and
// points[i] its index into positions (which lacks it when the file defines it after the face).
// A fan (0, i, i+1) when convex, else ear clipping (TriangulatePolygon, Polygon.h).
void TriangulateFace(const int *vertices, const int *points, int n, const std::vector<vec3> &positions,
                     std::vector<int3> &triangles);

}  // namespace abinitio
