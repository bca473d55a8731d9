// Tests for MeshBasics: normals, unit sizing, half-face reflection, creases and the face data file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"

using namespace abinitio;

namespace {

// Reads a whole file into a string (empty if it cannot be opened).
std::string ReadText(const std::string &path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The repository's digitized half face, parsed; fails the calling test if it does not parse.
void LoadFace(std::vector<vec3> &points, std::vector<int3> &triangles, std::vector<int2> &creases) {
    std::string text = ReadText(std::string(ABINITIO_SOURCE_DIR) + "/demos/data/face.txt");
    ASSERT_FALSE(text.empty()) << "demos/data/face.txt missing";
    std::string error;
    ASSERT_TRUE(ReadFaceData(text, points, triangles, creases, &error)) << error;
}

// An n by n grid of points in the z = 0 plane, triangles counter-clockwise seen from +z.
void FlatGrid(int n, std::vector<vec3> &points, std::vector<int3> &triangles) {
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) points.push_back(vec3(float(i), float(j) * 0.7f, 0));
    for (int j = 0; j + 1 < n; j++)
        for (int i = 0; i + 1 < n; i++) {
            int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
            triangles.push_back(int3(a, b, c));
            triangles.push_back(int3(a, c, d));
        }
}

// A 3x3 "roof": two planes meeting in a ridge along x = 0 (points 1, 4, 7), z = 1 - |x|.
void Roof(std::vector<vec3> &points, std::vector<int3> &triangles) {
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            points.push_back(vec3(float(i - 1), float(j), 1 - std::fabs(float(i - 1))));
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int a = j * 3 + i, b = a + 1, c = a + 4, d = a + 3;
            triangles.push_back(int3(a, b, c));
            triangles.push_back(int3(a, c, d));
        }
}

void ExpectNear(const vec3 &a, const vec3 &b, float tol = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace

TEST(MeshBasics, FlatGridNormalsAreAllPlusZ) {
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    FlatGrid(4, points, triangles);
    points.push_back(vec3(9, 9, 9));  // used by no triangle: must get a zero normal, not NaN
    SetVertexNormals(points, triangles, normals);
    ASSERT_EQ(normals.size(), points.size());
    for (size_t i = 0; i + 1 < normals.size(); i++) ExpectNear(normals[i], vec3(0, 0, 1));
    ExpectNear(normals.back(), vec3(0, 0, 0), 0);
}

TEST(MeshBasics, TriangleNormalFollowsCounterClockwiseOrder) {
    vec3 a(0, 0, 0), b(2, 0, 0), c(0, 3, 0);
    ExpectNear(TriangleNormal(a, b, c), vec3(0, 0, 1));
    ExpectNear(TriangleNormal(a, c, b), vec3(0, 0, -1));
    ExpectNear(TriangleNormal(a, b, vec3(4, 0, 0)), vec3(0, 0, 0), 0);  // degenerate: zero, not NaN
}

TEST(MeshBasics, CubeCornerNormalIsTheDiagonal) {
    // The three faces of the unit cube that meet at (1,1,1), each split through that corner; the
    // y and z faces are cyclic permutations of the x face, which keeps their winding outward.
    std::vector<vec3> xFace = {vec3(1, 0, 0), vec3(1, 1, 0), vec3(1, 1, 1), vec3(1, 0, 1)};
    std::vector<vec3> points;
    std::vector<int3> triangles;
    for (int axis = 0; axis < 3; axis++) {
        int base = int(points.size());
        for (vec3 p : xFace) {
            for (int k = 0; k < axis; k++) p = vec3(p.z, p.x, p.y);
            points.push_back(p);
        }
        triangles.push_back(int3(base, base + 1, base + 2));
        triangles.push_back(int3(base, base + 2, base + 3));
    }
    // share one corner point among the faces
    for (int3 &t : triangles)
        for (int k = 0; k < 3; k++)
            if (points[t[k]] == vec3(1, 1, 1)) t[k] = 2;
    for (int axis = 0; axis < 3; axis++) {
        vec3 outward(0, 0, 0);
        outward[axis] = 1;
        for (int k = 0; k < 2; k++) {
            const int3 &t = triangles[axis * 2 + k];
            ExpectNear(TriangleNormal(points[t.i1], points[t.i2], points[t.i3]), outward);
        }
    }
    std::vector<vec3> normals;
    SetVertexNormals(points, triangles, normals);
    float s = 1 / std::sqrt(3.f);
    ExpectNear(normals[2], vec3(s, s, s));
    ExpectNear(normals[0], vec3(1, 0, 0));  // a point on one face only keeps that face's normal
}

// Coordinates near the float limit overflow a float range (3e38 - -3e38) or centre (3e38 + 3.2e38):
// the result must still fill [-1, 1], not collapse to zero (a blank picture) or NaN.
TEST(MeshBasics, SetUnitSizeNearTheFloatLimit) {
    std::vector<vec3> spread = {vec3(-3e38f, 0, 0), vec3(3e38f, 1e38f, 0)};
    SetUnitSize(spread);
    EXPECT_NEAR(spread[0].x, -1, 1e-5f);
    EXPECT_NEAR(spread[1].x, 1, 1e-5f);
    EXPECT_NEAR(spread[1].y - spread[0].y, 1 / 3.f, 1e-5f);
    std::vector<vec3> far = {vec3(3e38f, 0, 0), vec3(3.2e38f, 2e37f, 0)};
    SetUnitSize(far);
    EXPECT_NEAR(far[0].x, -1, 1e-5f);
    EXPECT_NEAR(far[1].x, 1, 1e-5f);
    EXPECT_NEAR(far[1].y, 1, 1e-5f);
    std::vector<vec2> flat = {vec2(-3e38f, 0), vec2(3e38f, 0)};
    SetUnitSize(flat);
    EXPECT_NEAR(flat[0].x, -1, 1e-5f);
    EXPECT_NEAR(flat[1].x, 1, 1e-5f);
}

TEST(MeshBasics, SetUnitSizeCentresAndScalesUniformly) {
    std::vector<vec3> points = {vec3(10, 20, 5), vec3(14, 21, 6), vec3(12, 28, 5.5f)};
    SetUnitSize(points, 2);
    vec3 mn(1e9f), mx(-1e9f);
    for (const vec3 &p : points)
        for (int k = 0; k < 3; k++) {
            mn[k] = std::min(mn[k], p[k]);
            mx[k] = std::max(mx[k], p[k]);
        }
    // y had the largest extent (8): it spans exactly [-2, 2]; x and z keep their proportions
    EXPECT_NEAR(mn.y, -2, 1e-5f);
    EXPECT_NEAR(mx.y, 2, 1e-5f);
    EXPECT_NEAR(mx.x - mn.x, 4 * 0.5f, 1e-5f);
    EXPECT_NEAR(mx.z - mn.z, 1 * 0.5f, 1e-5f);
    for (int k = 0; k < 3; k++) EXPECT_NEAR(mn[k] + mx[k], 0, 1e-5f) << "axis " << k << " not centred";

    std::vector<vec2> flat = {vec2(-3, 1), vec2(5, 2), vec2(1, 3)};
    SetUnitSize(flat);
    EXPECT_NEAR(flat[0].x, -1, 1e-6f);
    EXPECT_NEAR(flat[1].x, 1, 1e-6f);
    EXPECT_NEAR(flat[0].y, -0.25f, 1e-6f);
    EXPECT_NEAR(flat[2].y, 0.25f, 1e-6f);

    std::vector<vec3> one = {vec3(3, 4, 5)};  // no extent: centred, never NaN
    SetUnitSize(one);
    ExpectNear(one[0], vec3(0, 0, 0), 0);
}

TEST(MeshBasics, ReflectHalfSharesMidLineAndKeepsOrientation) {
    // a half strip: column x = 0 (points 0, 2, 4) and x = 1 (1, 3, 5), with some relief
    std::vector<vec3> points = {vec3(0, 0, 1), vec3(1, 0, 0.5f), vec3(0.00001f, 1, 1.2f),
                                vec3(1, 1, 0), vec3(0, 2, 1),    vec3(1, 2, 0.3f)};
    std::vector<int3> triangles = {int3(0, 1, 3), int3(0, 3, 2), int3(2, 3, 5), int3(2, 5, 4)};
    std::vector<int2> creases = {int2(0, 2), int2(1, 3)};
    int n = int(points.size()), nMid = 3;
    ReflectHalf(points, triangles, 0, 1e-4f, &creases);
    EXPECT_EQ(int(points.size()), 2 * n - nMid);
    EXPECT_EQ(triangles.size(), 8u);
    EXPECT_EQ(points[2].x, 0) << "near-mid-line point should be snapped onto the mid-line";
    EXPECT_TRUE(ConsistentlyOriented(triangles));
    for (const int3 &t : triangles) EXPECT_GT(TriangleNormal(points[t.i1], points[t.i2], points[t.i3]).z, 0);
    // reflected points are mirror images of the originals, in order
    ExpectNear(points[n], vec3(-1, 0, 0.5f), 0);
    ExpectNear(points[n + 2], vec3(-1, 2, 0.3f), 0);
    // the mid-line crease (0,2) maps onto itself; (1,3) gets a mirrored twin
    ASSERT_EQ(creases.size(), 3u);
    EXPECT_EQ(creases[2], int2(n, n + 1));
    std::vector<vec3> normals;
    SetVertexNormals(points, triangles, normals);
    for (int i : {0, 2, 4}) EXPECT_NEAR(normals[i].x, 0, 1e-6f) << "crease at mid-line point " << i;
}

TEST(MeshBasics, ConsistentlyOrientedDetectsAFlippedTriangle) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    FlatGrid(3, points, triangles);
    EXPECT_TRUE(ConsistentlyOriented(triangles));
    std::swap(triangles[3].i1, triangles[3].i2);
    EXPECT_FALSE(ConsistentlyOriented(triangles));
    EXPECT_FALSE(ConsistentlyOriented({int3(0, 1, 1)}));
    EXPECT_FALSE(ConsistentlyOriented({int3(0, 1, 2), int3(1, 0, 3), int3(0, 1, 4)}));  // 3 on an edge
}

TEST(MeshBasics, FaceDataParsesAndIsWellFormed) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    LoadFace(points, triangles, creases);
    EXPECT_GE(points.size(), 60u);
    EXPECT_LE(points.size(), 100u);
    EXPECT_GE(triangles.size(), points.size());
    EXPECT_TRUE(ConsistentlyOriented(triangles));
    int midLine = 0;
    for (const vec3 &p : points) {
        EXPECT_GE(p.x, 0) << "the half face lies in x >= 0";
        if (p.x == 0) midLine++;
    }
    EXPECT_GE(midLine, 8) << "forehead, brow, nose, lips and chin should lie on x = 0";
    int facingFront = 0;
    for (const int3 &t : triangles)
        if (TriangleNormal(points[t.i1], points[t.i2], points[t.i3]).z > 0) facingFront++;
    EXPECT_GE(facingFront, int(0.9 * triangles.size())) << "triangles should face +z";
    // every point is used, and every crease is an edge of the mesh
    std::set<int> used;
    std::set<std::pair<int, int>> edges;
    for (const int3 &t : triangles)
        for (int k = 0; k < 3; k++) {
            used.insert(t[k]);
            edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
        }
    EXPECT_EQ(used.size(), points.size());
    EXPECT_FALSE(creases.empty());
    for (const int2 &c : creases)
        EXPECT_TRUE(edges.count({std::min(c.i1, c.i2), std::max(c.i1, c.i2)})) << c.i1 << "-" << c.i2;
    // the nose tip is the most forward point
    int front = 0;
    for (int i = 0; i < int(points.size()); i++)
        if (points[i].z > points[front].z) front = i;
    EXPECT_EQ(points[front].x, 0);
}

TEST(MeshBasics, ReflectedFaceHasNoMidLineCrease) {
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    LoadFace(points, triangles, creases);
    int n = int(points.size()), nMid = 0;
    for (const vec3 &p : points) nMid += p.x == 0;
    ReflectHalf(points, triangles, 0, 1e-3f);
    EXPECT_EQ(int(points.size()), 2 * n - nMid);
    EXPECT_TRUE(ConsistentlyOriented(triangles));
    SetUnitSize(points);
    SetVertexNormals(points, triangles, normals);
    for (int i = 0; i < n; i++)
        if (points[i].x == 0) {
            EXPECT_NEAR(normals[i].x, 0, 1e-4f) << "mid-line point " << i;
            EXPECT_GT(length(normals[i]), 0.99f);
        }
}

TEST(MeshBasics, SplitCreasesDuplicatesOnlyExtraFans) {
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    Roof(points, triangles);
    SetVertexNormals(points, triangles, normals);
    ExpectNear(normals[4], vec3(0, 0, 1));  // smooth: the ridge averages the two planes

    // the whole ridge creased: each of its three points has a fan on either side, so gets one copy
    std::vector<vec3> full = points;
    std::vector<int3> fullTriangles = triangles;
    SplitCreases(full, fullTriangles, {int2(1, 4), int2(4, 7)});
    ASSERT_EQ(full.size(), 12u);
    EXPECT_TRUE(ConsistentlyOriented(fullTriangles));
    for (size_t i = 0; i < triangles.size(); i++)
        for (int k = 0; k < 3; k++) EXPECT_EQ(full[fullTriangles[i][k]], points[triangles[i][k]]);
    SetVertexNormals(full, fullTriangles, normals);
    float s = 1 / std::sqrt(2.f);
    for (int ridge : {1, 4, 7}) {
        // one copy is on the left plane, the other on the right
        std::vector<vec3> sides;
        for (int i = 0; i < int(full.size()); i++)
            if (full[i] == points[ridge]) sides.push_back(normals[i]);
        ASSERT_EQ(sides.size(), 2u);
        EXPECT_NEAR(std::fabs(sides[0].x), s, 1e-5f);
        EXPECT_NEAR(sides[0].x, -sides[1].x, 1e-5f);
        EXPECT_NEAR(sides[0].z, s, 1e-5f);
    }
    ExpectNear(normals[0], vec3(-s, 0, s));  // off the crease, unchanged

    // half the ridge creased: the boundary end splits; the interior end has one fan and does not
    std::vector<vec3> half = points;
    std::vector<int3> halfTriangles = triangles;
    SplitCreases(half, halfTriangles, {int2(1, 4)});
    EXPECT_EQ(half.size(), 10u);
    EXPECT_EQ(half[9], points[1]);
}

TEST(MeshBasics, FaceCreasesGiveTwoNormalsAlongTheUpperLip) {
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    LoadFace(points, triangles, creases);
    ReflectHalf(points, triangles, 0, 1e-3f, &creases);
    SetUnitSize(points);
    size_t before = points.size();
    SplitCreases(points, triangles, creases);
    EXPECT_GT(points.size(), before);
    EXPECT_TRUE(ConsistentlyOriented(triangles));
    SetVertexNormals(points, triangles, normals);
    // every copy differs in normal from the point it was copied from
    int sharp = 0;
    for (size_t i = before; i < points.size(); i++)
        for (size_t j = 0; j < before; j++)
            if (points[j] == points[i] && dot(normals[i], normals[j]) < 0.999f) sharp++;
    EXPECT_EQ(sharp, int(points.size() - before));
}

// A two-triangle strip bent along its shared edge (points 2 and 3), whose two sides have different
// uvs there, as a texture seam does: the reader keeps the split vertices, and the normals averaged
// per position agree on both sides of the seam (per vertex, each side had only its own facet).
TEST(MeshBasics, SeamVerticesGetOneNormalPerPosition) {
    std::string file = (std::filesystem::temp_directory_path() / "abinitio-seam-strip.obj").string();
    std::ofstream(file) << "v -1 0 0\nv 0 0 1\nv 0 1 1\nv 1 1 0\n"
                           "vt 0 0\nvt .5 0\nvt .5 1\nvt .6 0\nvt 1 1\nvt .6 1\n"
                           "f 1/1 2/2 3/3\nf 2/4 4/5 3/6\n";
    std::vector<vec3> points, normals;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(file, points, triangles, nullptr, &uvs, &error)) << error;
    std::filesystem::remove(file);
    ASSERT_EQ(points.size(), 6u) << "one vertex per (position, uv)";
    ASSERT_EQ(triangles.size(), 2u);
    // the copies of each seam point: same position, different uv
    std::vector<std::pair<int, int>> seam;
    for (int i = 0; i < 6; i++)
        for (int j = i + 1; j < 6; j++)
            if (points[i] == points[j]) {
                EXPECT_NE(uvs[i], uvs[j]);
                seam.push_back({i, j});
            }
    ASSERT_EQ(seam.size(), 2u);
    SetVertexNormalsByPosition(points, triangles, normals);
    ASSERT_EQ(normals.size(), points.size());
    float s = 1 / std::sqrt(2.f);
    for (auto [i, j] : seam) {
        EXPECT_EQ(normals[i], normals[j]) << "seam vertices " << i << " and " << j;
        ExpectNear(normals[i], vec3(0, 0, 1));  // the average of the two facets
    }
    for (int i = 0; i < 6; i++)
        if (points[i].x != 0) ExpectNear(normals[i], vec3(points[i].x < 0 ? -s : s, 0, s));
    // SetVertexNormals keeps duplicates apart (creases need that): each side its own facet
    SetVertexNormals(points, triangles, normals);
    EXPECT_LT(dot(normals[seam[0].first], normals[seam[0].second]), .01f);
}

// Positions are compared exactly, except that -0 and +0 are one position.
TEST(MeshBasics, NormalsByPositionJoinOnlyEqualPoints) {
    std::vector<vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.f, 0, 0}, {0, 1e-6f, 1}, {1, 0, 0}};
    std::vector<int3> triangles = {{0, 1, 2}, {3, 4, 5}};
    std::vector<vec3> normals;
    SetVertexNormalsByPosition(points, triangles, normals);
    EXPECT_EQ(normals[0], normals[3]) << "-0 and +0";
    EXPECT_EQ(normals[1], normals[5]);
    ExpectNear(normals[2], vec3(0, 0, 1));  // (0, 1, 0) is not (0, 1e-6, 1)
    EXPECT_GT(length(normals[0] - normals[2]), .1f);
}

TEST(MeshBasics, MalformedInputReportsTheLine) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    std::string error;
    std::string good = "# a triangle\nv 0 0 0\nv 1 0 0  # comment\n\nv 0 1 0\nt 0 1 2\nc 0 1\n";
    ASSERT_TRUE(ReadFaceData(good, points, triangles, creases, &error)) << error;
    EXPECT_EQ(points.size(), 3u);
    EXPECT_EQ(triangles.size(), 1u);
    EXPECT_EQ(creases.size(), 1u);
    ExpectNear(points[1], vec3(1, 0, 0), 0);

    struct Case {
        std::string text, expect;
    };
    std::vector<Case> cases = {
        {"v 0 0 0\nv 1 x 0\n", "line 2:"},
        {"v 0 0 0\nv 1 0\n", "line 2:"},
        {"v 0 0 0\n\nq 1 2 3\n", "line 3:"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nt 0 1 3\n", "line 4:"},  // out of range
        {"t 0 1 5\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "line 1:"},  // checked once all points are read
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nt 0 -1 2\n", "line 4:"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nt 0 1 1\n", "line 4:"},
        {"v 0 0 0\nv 1 0 0\nc 0 9\n", "line 3:"},
        {"v 0 0 0 7\n", "line 1:"},
        {"v 0 0 nan\n", "line 1:"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nt 0 1 2.5\n", "line 4:"},
        {"v 0 0 0\nt 0 1 99999999999999999999\n", "line 2:"},
    };
    for (const Case &c : cases) {
        error.clear();
        EXPECT_FALSE(ReadFaceData(c.text, points, triangles, creases, &error)) << c.text;
        EXPECT_EQ(error.rfind(c.expect, 0), 0u) << "text: " << c.text << "error: " << error;
        EXPECT_TRUE(points.empty() && triangles.empty() && creases.empty());
    }
    EXPECT_FALSE(ReadFaceData("v 1\n", points, triangles, creases, nullptr));  // no error string wanted
}
