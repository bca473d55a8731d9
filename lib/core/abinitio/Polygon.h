// Polygon.h: splitting a polygon (convex or not, possibly a little non-planar) into triangles.
#pragma once
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio {

// Triangulates the polygon whose corners are points[corners[0]], points[corners[1]], ... in order;
// the triangles hold entries of corners and keep the polygon's orientation (its winding, so its
// normal). A convex polygon is split into the fan (0,i,i+1); any other by ear clipping in the
// polygon's plane (the plane of its Newell normal), so a concave polygon, or one with a hole joined
// to its outline by a bridge edge (a keyhole), is covered only where it is filled. Always gives
// corners.size() - 2 triangles (none for fewer than 3 corners): a degenerate polygon (collinear or
// repeated corners, zero area) is fanned, and where no ear is left (a self-intersecting polygon) the
// most convex corner is cut. Where ear clipping would take more than kMaxEarClippingWork corner tests
// (corners x reflex corners up front, then counted as it goes) the fan is used, so a huge or
// pathological face cannot stall a reader.
std::vector<int3> TriangulatePolygon(const std::vector<vec3> &points, const std::vector<int> &corners);

// The work (corner-against-reflex-corner tests) above which a non-convex polygon is fanned instead.
constexpr double kMaxEarClippingWork = 1e7;

}  // namespace abinitio
