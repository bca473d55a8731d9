// TriangulatePolygon: convex polygons fan, concave and keyhole polygons are ear-clipped in their plane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>

#include "abinitio/MeshIO.h"
#include "abinitio/Polygon.h"

using namespace abinitio;

namespace {

// The corners 0, 1, ..., n-1.
std::vector<int> Ring(size_t n) {
    std::vector<int> corners(n);
    std::iota(corners.begin(), corners.end(), 0);
    return corners;
}

// Points in the z = 0 plane.
std::vector<vec3> Flat(std::initializer_list<vec2> xy) {
    std::vector<vec3> points;
    for (vec2 p : xy) points.push_back(vec3(p.x, p.y, 0));
    return points;
}

// Twice the signed area of triangle t seen from +z.
double SignedArea(const std::vector<vec3> &p, const int3 &t) {
    const vec3 &a = p[t.i1], &b = p[t.i2], &c = p[t.i3];
    return (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x);
}

// Whether (x, y) lies strictly inside any triangle (in the z = 0 plane).
bool Covered(const std::vector<vec3> &p, const std::vector<int3> &triangles, double x, double y) {
    for (const int3 &t : triangles) {
        auto side = [&](int i, int j) {
            return (double(p[j].x) - p[i].x) * (y - p[i].y) - (double(p[j].y) - p[i].y) * (x - p[i].x);
        };
        double s1 = side(t.i1, t.i2), s2 = side(t.i2, t.i3), s3 = side(t.i3, t.i1);
        if ((s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0)) return true;
    }
    return false;
}

// Checks a counter-clockwise triangulation: n - 2 triangles, none turned over, total area `area`
// (with no triangle turned over, a total equal to the polygon's means no overlap).
void ExpectTiles(const std::vector<vec3> &p, const std::vector<int3> &triangles, size_t n, double area) {
    ASSERT_EQ(triangles.size(), n - 2);
    double total = 0;
    for (const int3 &t : triangles) {
        EXPECT_GE(SignedArea(p, t), -1e-9) << t.i1 << " " << t.i2 << " " << t.i3;
        total += SignedArea(p, t) / 2;
    }
    EXPECT_NEAR(total, area, 1e-6);
}

}  // namespace

TEST(Polygon, ConvexPolygonIsTheFan) {
    std::vector<vec3> p;
    for (int i = 0; i < 7; i++) p.push_back(vec3(std::cos(i * 0.9f), std::sin(i * 0.9f), 0.3f));
    std::vector<int3> t = TriangulatePolygon(p, Ring(7));
    ASSERT_EQ(t.size(), 5u);
    for (int i = 0; i < 5; i++) EXPECT_EQ(t[i], int3(0, i + 1, i + 2));
}

TEST(Polygon, TrianglesHoldTheCornerEntriesNotPositions) {
    std::vector<vec3> p = Flat({{9, 9}, {0, 0}, {1, 0}, {1, 1}, {0, 1}});
    std::vector<int3> t = TriangulatePolygon(p, {1, 2, 3, 4});
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0], int3(1, 2, 3));
    EXPECT_EQ(t[1], int3(1, 3, 4));
}

TEST(Polygon, ConcavePolygonLeavesItsNotchEmpty) {
    // a dart, counter-clockwise, reflex at (2, 1): the fan from (0, 0) would fill the notch below it
    std::vector<vec3> p = Flat({{0, 0}, {2, 1}, {4, 0}, {2, 4}});
    std::vector<int3> t = TriangulatePolygon(p, Ring(4));
    ExpectTiles(p, t, 4, 6.0);  // the big triangle's 8 less the notch's 2
    EXPECT_FALSE(Covered(p, t, 2, 0.5));
    EXPECT_TRUE(Covered(p, t, 2.2, 2));
}

TEST(Polygon, ConcaveCombIsCoveredOnlyWhereFilled) {
    // a comb of three teeth (12 corners), counter-clockwise: base y 0..1, teeth up to y = 3
    std::vector<vec3> p = Flat(
        {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
    std::vector<int3> t = TriangulatePolygon(p, Ring(12));
    ExpectTiles(p, t, 12, 5 + 3 * 2);
    EXPECT_FALSE(Covered(p, t, 1.5, 2));  // between the teeth
    EXPECT_FALSE(Covered(p, t, 3.5, 2));
    EXPECT_TRUE(Covered(p, t, 2.4, 2.1));  // in a tooth
}

TEST(Polygon, KeyholeWithABridgeEdgeLeavesTheHoleEmpty) {
    // a 4x4 square with a 2x2 hole, joined by a bridge from (0,0) to (1,1) walked both ways: outline
    // counter-clockwise, the hole clockwise; corners 0 and 4, 5 and 9 are the same points, as an OBJ
    // face "f 1 2 3 4 1 5 8 7 6 5" names them
    std::vector<vec3> p = Flat({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}});
    std::vector<int> corners = {0, 1, 2, 3, 0, 4, 7, 6, 5, 4};
    std::vector<int3> t = TriangulatePolygon(p, corners);
    ExpectTiles(p, t, corners.size(), 16 - 4);
    EXPECT_FALSE(Covered(p, t, 2, 2));  // the hole's middle
    EXPECT_FALSE(Covered(p, t, 1.2, 2.8));
    EXPECT_TRUE(Covered(p, t, 0.5, 2));  // the frame around it
    EXPECT_TRUE(Covered(p, t, 3.6, 3.3));
}

TEST(Polygon, CollinearCornersGiveNoOverlap) {
    // an L with extra corners along its straight edges
    std::vector<vec3> p = Flat({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {1, 3}, {0, 3}, {0, 1.5f}});
    std::vector<int3> t = TriangulatePolygon(p, Ring(9));
    ExpectTiles(p, t, 9, 2 + 2);
    EXPECT_FALSE(Covered(p, t, 1.5, 1.5));  // outside the L's corner
}

TEST(Polygon, DegeneratePolygonsKeepTheirTriangleCount) {
    std::vector<vec3> line = Flat({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}});
    EXPECT_EQ(TriangulatePolygon(line, Ring(5)).size(), 3u);
    std::vector<vec3> same(6, vec3(1, 2, 3));
    EXPECT_EQ(TriangulatePolygon(same, Ring(6)).size(), 4u);
    std::vector<vec3> square = Flat({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    EXPECT_EQ(TriangulatePolygon(square, {0, 1, 1, 2, 3}).size(), 3u);  // a repeated corner
    std::vector<vec3> nan = Flat({{0, 0}, {1, 0}, {NAN, 1}, {0, 1}});
    EXPECT_EQ(TriangulatePolygon(nan, Ring(4)).size(), 2u);
    EXPECT_TRUE(TriangulatePolygon(square, {0, 1}).empty());
    // a bow tie crosses itself: no ear exists everywhere, but it still gets n - 2 triangles
    std::vector<vec3> bowtie = Flat({{0, 0}, {2, 2}, {2, 0}, {0, 2}, {-1, 1}});
    EXPECT_EQ(TriangulatePolygon(bowtie, Ring(5)).size(), 3u);
}

TEST(Polygon, OrientationIsKeptInAnyPlane) {
    // the dart, clockwise seen from +z and tilted out of the z = 0 plane: every triangle's normal
    // must point the way the polygon's does (here toward -z, and a little +x)
    std::vector<vec3> p;
    for (vec2 q : {vec2(2, 4), vec2(4, 0), vec2(2, 1), vec2(0, 0)}) p.push_back(vec3(q.x, q.y, 0.5f * q.x));
    std::vector<int3> t = TriangulatePolygon(p, Ring(4));
    ASSERT_EQ(t.size(), 2u);
    for (const int3 &tri : t) {
        vec3 n = cross(p[tri.i2] - p[tri.i1], p[tri.i3] - p[tri.i1]);
        EXPECT_LT(n.z, 0);
        EXPECT_GT(n.x, 0);
    }
    std::vector<vec3> flat = Flat({{2, 4}, {4, 0}, {2, 1}, {0, 0}});
    EXPECT_FALSE(Covered(flat, TriangulatePolygon(flat, Ring(4)), 2, 0.5));
}

TEST(Polygon, HugeConcavePolygonIsFannedRatherThanStalling) {
    // 40000 corners, every other one reflex (a star): over the work limit, so fanned at once
    std::vector<vec3> p;
    int n = 40000;
    for (int i = 0; i < n; i++) {
        float r = i % 2 ? 0.5f : 1.0f, a = 6.2831853f * i / n;
        p.push_back(vec3(r * std::cos(a), r * std::sin(a), 0));
    }
    std::vector<int3> t = TriangulatePolygon(p, Ring(n));
    ASSERT_EQ(t.size(), size_t(n - 2));
    EXPECT_EQ(t[5], int3(0, 6, 7));
}

TEST(Polygon, ObjReaderSplitsAKeyholeFaceByEarClipping) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(ABINITIO_SOURCE_DIR "/tests/data/keyhole_face.obj", points, triangles, nullptr,
                             nullptr, &error))
        << error;
    ExpectTiles(points, triangles, 10, 16 - 4);
    EXPECT_FALSE(Covered(points, triangles, 2, 2));  // the hole, which the fan from corner 1 filled
    EXPECT_TRUE(Covered(points, triangles, 0.5, 2));
}

TEST(Polygon, ObjReaderFansAFaceThatNamesALaterVertex) {
    std::string path = testing::TempDir() + "abinitio_forward_face.obj", error;
    std::ofstream(path) << "v 0 0 0\nv 2 1 0\nf 1 2 3 4\nv 4 0 0\nv 2 4 0\n";
    std::vector<vec3> points;
    std::vector<int3> triangles;
    ASSERT_TRUE(ReadAsciiObj(path, points, triangles, nullptr, nullptr, &error)) << error;
    ASSERT_EQ(triangles.size(), 2u);
    EXPECT_EQ(triangles[0], int3(0, 1, 2));
    std::remove(path.c_str());
}
