// MeshIO.h: reading and writing STL and OBJ meshes (book chapter 15, secs 15.1-15.2), with the book's
// names. No OpenGL here: the readers fill plain arrays that Mesh buffers later.
//
// Every function reports failure by returning false and, when `error` is given, setting it to
// "FILE:LINE: problem" (or "FILE: problem" when no line applies); the outputs are then left empty.
// Nothing throws: bad input and out-of-memory are both turned into a false return.
// Writers write a temporary file beside the target and rename it over the target, so an existing
// file is either replaced whole or left as it was.
#pragma once
#include <string>
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio {

// The lower-case extension of a file name, with its dot (".stl" of "dir/Model.STL"); "" if it has
// none. The mesh readers and the viewer tell an .obj from an .stl by it.
std::string FileExtension(const std::string &name);

// ---------------------------------------------------------------- STL (sec 15.1)

// Reads an ASCII or binary STL file as the book draws it with glDrawArrays: every three points are one
// triangle, and each point carries its facet's normal. A facet normal of zero in the file (many
// exporters write one) is replaced by the normal computed from the triangle's points.
// Binary is recognized by its size (84 + 50*N bytes with N the header's triangle count), since binary
// headers often begin with "solid" too; otherwise a file that begins with "solid" is read as ASCII.
bool ReadSTL(const std::string &filename, std::vector<vec3> &points, std::vector<vec3> &normals,
             std::string *error = nullptr);

// Reads an ASCII or binary STL file's points only, three a facet (triangle i is points 3i, 3i+1, 3i+2),
// for drawing faceted with glDrawArrays: no normals and no index array are made. The checks and
// messages are ReadSTL's (a non-finite facet normal is refused too).
bool ReadSTLPoints(const std::string &filename, std::vector<vec3> &points, std::string *error = nullptr);

// Reads an STL file as an indexed mesh for glDrawElements: bit-identical points are welded into one
// (0 and -0 count as equal; the first seen is kept), so a closed STL model becomes a closed indexed
// mesh. Points are numbered in the order they first appear.
bool ReadSTL(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
             std::string *error = nullptr);

// Writes triangles as binary or ASCII STL, each facet with the normal computed from its points.
bool WriteSTL(const std::string &filename, const std::vector<vec3> &points,
              const std::vector<int3> &triangles, bool binary = true, std::string *error = nullptr);

// ---------------------------------------------------------------- OBJ (sec 15.2)

// A named run of triangles, from a "g" (group) or "usemtl" (material) statement: triangles
// [start, start + count) of the output came from faces after that statement.
struct ObjRange {
    std::string name;
    int start = 0, count = 0;
};

// What an OBJ file says besides geometry, for callers that want it (the Mesh class, materials).
struct ObjInfo {
    std::vector<std::string> mtllibs;  // "mtllib" file names as written ("\ " unescaped to a space)
    std::vector<ObjRange> groups;      // "g" statements in order; empty ranges are dropped
    std::vector<ObjRange> materials;   // "usemtl" statements in order; empty ranges are dropped
    int nLineStatements = 0, nPointStatements = 0;  // "l" and "p" primitives are counted, not kept
};

// Reads an ASCII OBJ file (sec 15.2). Faces may use v, v/vt, v//vn or v/vt/vn corners with
// 1-based or negative (relative) indices; polygons are triangulated by TriangulatePolygon (a fan when
// convex, ear clipping in their plane otherwise, so concave faces stay concave). Each distinct
// corner triplet becomes one vertex, so triangles index points, normals and uvs alike and are ready for
// glDrawElements. Only the attributes asked for take part: with normals == nullptr the vn lines are
// counted but not parsed, and the vn indices are neither read into the triplet nor range-checked (so
// needless vertex splits are avoided); likewise vt with uvs == nullptr. When some
// corners lack an attribute that others have, those vertices get (0,0,0) or (0,0).
// A file with no faces gives its points only (a point cloud). Other statements (o, g, s, usemtl,
// mtllib, l, p, vp, ...) are accepted and ignored; `info`, when given, collects groups and materials.
// Degenerate polygons (repeated corners) are kept: dropping them would change the triangle count.
// Fails on: a missing, empty or binary file, a file without vertices, malformed or non-finite numbers,
// an index of 0 or out of range, and a face with fewer than 3 corners. UTF-16 files (with a byte-order
// mark) are read when all their characters are ASCII; a UTF-8 byte-order mark is skipped.
bool ReadAsciiObj(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
                  std::vector<vec3> *normals = nullptr, std::vector<vec2> *uvs = nullptr,
                  std::string *error = nullptr, ObjInfo *info = nullptr);

// Writes points with optional per-vertex normals and uvs (empty or the same size as points) and
// triangles as an OBJ file; numbers are written in the shortest form that reads back exactly.
bool WriteAsciiObj(const std::string &filename, const std::vector<vec3> &points,
                   const std::vector<int3> &triangles, const std::vector<vec3> *normals = nullptr,
                   const std::vector<vec2> *uvs = nullptr, std::string *error = nullptr);

// The arrays of one mesh, so a call reads ReadAsciiObj(file, mesh) rather than five arguments.
struct MeshData {
    std::vector<vec3> points, normals;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
};

// ReadAsciiObj into a MeshData, asking for normals and uvs (empty when the file has none).
bool ReadAsciiObj(const std::string &filename, MeshData &mesh, std::string *error = nullptr,
                  ObjInfo *info = nullptr);

// WriteAsciiObj of a MeshData (normals and uvs written when they have one entry per point).
bool WriteAsciiObj(const std::string &filename, const MeshData &mesh, std::string *error = nullptr);

}  // namespace abinitio
