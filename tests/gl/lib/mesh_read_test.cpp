// ReadMeshFile: an STL read without welding keeps three points and the facet normal per facet (what
// `abinitio view` draws), welded shares the points of a closed model, and an OBJ citing normals or uvs
// it lacks is read without them, with a warning.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../Harness.h"
#include "abinitio/Mesh.h"

namespace abinitio::test {
namespace {

TEST(ReadMeshFile, StlUnweldedKeepsThreePointsAndTheNormalPerFacet) {
    // a tetrahedron: 4 points, 4 outward-facing triangles
    std::vector<vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<int3> triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    std::string stl = OutputDir() + "/read-mesh-file.stl", error;
    ASSERT_TRUE(WriteSTL(stl, points, triangles, true, &error)) << error;

    MeshData welded, unwelded;
    ASSERT_TRUE(ReadMeshFile(stl, welded, {.standardize = false}, &error)) << error;
    EXPECT_EQ(welded.points.size(), 4u);
    ASSERT_TRUE(ReadMeshFile(stl, unwelded, {.standardize = false, .weldStl = false}, &error)) << error;
    ASSERT_EQ(unwelded.points.size(), 12u);
    ASSERT_EQ(unwelded.normals.size(), 12u);
    ASSERT_EQ(unwelded.triangles.size(), 4u);
    for (int i = 0; i < 4; i++) {
        EXPECT_TRUE(unwelded.triangles[size_t(i)] == int3(3 * i, 3 * i + 1, 3 * i + 2)) << "triangle " << i;
        // the points are the file's, in its order
        for (int k = 0; k < 3; k++) {
            vec3 expected = points[size_t(triangles[size_t(i)][k])], got = unwelded.points[size_t(3 * i + k)];
            EXPECT_TRUE(got.x == expected.x && got.y == expected.y && got.z == expected.z) << 3 * i + k;
        }
    }
    // the fourth facet's normal points away from the origin, along (1, 1, 1)
    vec3 n = unwelded.normals[9];
    EXPECT_NEAR(n.x, .57735f, 1e-4f);
    EXPECT_NEAR(n.y, .57735f, 1e-4f);
    EXPECT_NEAR(n.z, .57735f, 1e-4f);
    // points only: the same points, and nothing else made
    MeshData alone;
    ASSERT_TRUE(
        ReadMeshFile(stl, alone, {.standardize = false, .weldStl = false, .stlPointsOnly = true}, &error))
        << error;
    ASSERT_EQ(alone.points.size(), 12u);
    for (size_t i = 0; i < 12; i++) EXPECT_TRUE(alone.points[i] == unwelded.points[i]) << i;
    EXPECT_TRUE(alone.normals.empty() && alone.triangles.empty() && alone.uvs.empty());
    EXPECT_FALSE(
        ReadMeshFile(OutputDir() + "/no-such.stl", alone, {.weldStl = false, .stlPointsOnly = true}, &error));
    EXPECT_NE(error.find("no-such.stl"), std::string::npos) << error;
    EXPECT_FALSE(ReadMeshFile(OutputDir() + "/no-such.stl", unwelded, {.weldStl = false}, &error));
    EXPECT_NE(error.find("no-such.stl"), std::string::npos) << error;
}

}  // namespace
// An OBJ whose faces cite normals (or uvs) the file lacks is shown, with its normals computed and a
// warning naming the file, line and problem; any other error still fails.
TEST(ReadMeshFile, ObjCitingMissingNormalsOrUvsIsReadWithoutThem) {
    auto write = [](const std::string &name, const std::string &text) {
        std::string file = OutputDir() + "/" + name;
        std::ofstream(file) << text;
        return file;
    };
    std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    std::string noNormals = write("cites-normals.obj", square + "f 1/1/1 2/2/2 3/3/3 4/4/4\n");
    std::string noUvs = write("cites-uvs.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/5 2/6 3/7\n");
    std::string badVertex = write("cites-vertices.obj", square + "f 1/1/1 2/2/2 9/3/3\n");
    MeshData data;
    std::string error;
    testing::internal::CaptureStderr();
    ASSERT_TRUE(ReadMeshFile(noNormals, data, {}, &error)) << error;
    std::string said = testing::internal::GetCapturedStderr();
    EXPECT_EQ(data.triangles.size(), 2u);
    EXPECT_EQ(data.normals.size(), data.points.size());
    EXPECT_EQ(data.uvs.size(), data.points.size());  // the uvs it has are kept
    for (const vec3 &n : data.normals) EXPECT_NEAR(std::fabs(n.z), 1, 1e-5f);
    EXPECT_NE(said.find("warning: " + noNormals + ":9: normal index 4 out of range (the file has 0)"),
              std::string::npos)
        << said;
    testing::internal::CaptureStderr();
    ASSERT_TRUE(ReadMeshFile(noUvs, data, {}, &error)) << error;
    said = testing::internal::GetCapturedStderr();
    EXPECT_EQ(data.triangles.size(), 1u);
    EXPECT_TRUE(data.uvs.empty());
    EXPECT_NE(said.find("without its normals and texture coordinates"), std::string::npos) << said;
    EXPECT_FALSE(ReadMeshFile(badVertex, data, {}, &error));
    EXPECT_NE(error.find("vertex index 9 out of range"), std::string::npos) << error;
}

}  // namespace abinitio::test
