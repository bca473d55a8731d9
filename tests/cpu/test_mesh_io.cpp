// Tests for MeshIO (STL and OBJ reading and writing) and MeshTopology (Euler characteristic, genus,
// closed-manifold test, triangle adjacency, tangent axes). Tests that read /work/shared skip when it is
// absent; the tinyobjloader comparison is built only when that library was found.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "TempDir.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/Polygon.h"

#ifdef ABINITIO_HAVE_TINYOBJLOADER
#include <tiny_obj_loader.h>
#endif

using namespace abinitio;
namespace fs = std::filesystem;

namespace {

// The shared assets folder, or "" (and the caller skips) when this checkout has none.
std::string SharedAssets() {
    std::string dir = std::string(ABINITIO_SOURCE_DIR) + "/../shared/assets";
    return fs::is_directory(dir) ? dir : std::string();
}

#define REQUIRE_SHARED(dir)                                    \
    std::string dir = SharedAssets();                          \
    if (dir.empty())                                           \
    GTEST_SKIP() << "no shared assets at " ABINITIO_SOURCE_DIR \
                    "/../shared/assets "                       \
                    "(the real-mesh checks need the team's shared folder)"

using abinitio::test::TempDir;  // TempDir.h

// The 4 points and 4 outward triangles of a tetrahedron.
void Tetrahedron(std::vector<vec3> &points, std::vector<int3> &triangles) {
    points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
}

// An n by m torus: a grid wrapped in both directions, triangles wound outward.
void Torus(int n, int m, std::vector<vec3> &points, std::vector<int3> &triangles) {
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++) {
            float a = 2 * Pi * i / n, b = 2 * Pi * j / m, r = 2 + std::cos(b);
            points.push_back(vec3(r * std::cos(a), r * std::sin(a), std::sin(b)));
        }
    auto id = [&](int i, int j) { return (i % n) * m + (j % m); };
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++) {
            triangles.push_back(int3(id(i, j), id(i + 1, j), id(i + 1, j + 1)));
            triangles.push_back(int3(id(i, j), id(i + 1, j + 1), id(i, j + 1)));
        }
}

// True if error names the file and, when line > 0, that line ("file:line:").
bool NamesFileAndLine(const std::string &error, const std::string &file, int line) {
    std::string prefix = file + (line > 0 ? ":" + std::to_string(line) + ":" : ":");
    return error.rfind(prefix, 0) == 0;
}

}  // namespace

// ---------------------------------------------------------------- OBJ

// std::from_chars parsing must agree with strtof bit for bit on many random values and notations.
// The extension the readers and the viewer go by: lower case, with its dot, of the name only.
TEST(MeshIO, FileExtensionIsTheNamesOwnInLowerCase) {
    EXPECT_EQ(FileExtension("model.stl"), ".stl");
    EXPECT_EQ(FileExtension("dir/Model.STL"), ".stl");
    EXPECT_EQ(FileExtension("a.b/teapot.Obj"), ".obj");
    EXPECT_EQ(FileExtension("a.stl/teapot"), "");
    EXPECT_EQ(FileExtension("C:\\x.y\\mesh"), "");
    EXPECT_EQ(FileExtension("noextension"), "");
    EXPECT_EQ(FileExtension(""), "");
}

TEST(MeshIO, FloatParsingMatchesStrtof) {
    TempDir dir;
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> mant(-10, 10);
    std::uniform_int_distribution<int> expo(-30, 30), form(0, 5);
    std::vector<std::string> texts;
    std::string obj;
    for (int i = 0; i < 60000; i++) {
        double x = mant(rng) * std::pow(10.0, expo(rng));
        char buf[64];
        switch (form(rng)) {
            case 0:
                std::snprintf(buf, sizeof(buf), "%.9g", x);
                break;
            case 1:
                std::snprintf(buf, sizeof(buf), "%.6f", x);
                break;
            case 2:
                std::snprintf(buf, sizeof(buf), "%e", x);
                break;
            case 3:
                std::snprintf(buf, sizeof(buf), "%.17g", x);
                break;  // more digits than a float holds
            case 4:
                std::snprintf(buf, sizeof(buf), "%.3E", x);
                break;
            default:
                std::snprintf(buf, sizeof(buf), "%.20f", x);
                break;  // long fixed notation
        }
        texts.push_back(buf);
        if (i % 3 == 2) obj += "v " + texts[i - 2] + " " + texts[i - 1] + " " + texts[i] + "\n";
    }
    std::string file = dir.Write("floats.obj", obj);
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(file, points, triangles, nullptr, nullptr, &error)) << error;
    ASSERT_EQ(points.size(), texts.size() / 3);
    int mismatches = 0;
    for (size_t i = 0; i < texts.size(); i++) {
        float expected = std::strtof(texts[i].c_str(), nullptr), got = points[i / 3][int(i % 3)];
        if (std::memcmp(&expected, &got, 4) != 0 && mismatches++ < 5)
            ADD_FAILURE() << texts[i] << ": strtof " << expected << ", ours " << got;
    }
    EXPECT_EQ(mismatches, 0);
}

// Every statement form the reader knows, and the ones it must skip.
TEST(MeshIO, ObjStatementForms) {
    TempDir dir;
    std::string file = dir.Write("forms.obj",
                                 "# comment\n"
                                 "mtllib forms.mtl\n"
                                 "o thing\n"
                                 "\t v  0 0 0   \n"  // leading tab, extra blanks
                                 "v 1 0 0 0.5\n"     // a w component, ignored
                                 "v 1 1 0 1 0 0\n"   // vertex colour, ignored
                                 "v 0 1 0\n"
                                 "vt 0 0\nvt 1 0 0\nvt 1 1\nvt 0.5\n"  // 2, 3 and 1 components
                                 "vn 0 0 1\n"
                                 "vp 0.5 0.5\n"
                                 "s 1\ng side\nusemtl red\n"
                                 "f 1 2 3\n"              // v
                                 "f 1/1 3/3 4/4\n"        // v/vt
                                 "f 1//1 2//1 3//1\n"     // v//vn
                                 "f 1/1/1 2/2/1 3/3/1\n"  // v/vt/vn
                                 "l 1 2\np 3\ncurv 0 1 1 2\n"
                                 "unknownstatement 1 2 3\n");
    std::vector<vec3> points, normals;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    std::string error;
    ObjInfo info;
    ASSERT_TRUE(ReadAsciiObj(file, points, triangles, &normals, &uvs, &error, &info)) << error;
    ASSERT_EQ(triangles.size(), 4u);
    // distinct triplets: (1,-,-) (2,-,-) (3,-,-) (1,1,-) (3,3,-) (4,4,-) (1,-,1) (2,-,1) (3,-,1) (1,1,1)
    // (2,2,1) (3,3,1)
    EXPECT_EQ(points.size(), 12u);
    ASSERT_EQ(normals.size(), points.size());
    ASSERT_EQ(uvs.size(), points.size());
    EXPECT_EQ(points[triangles[1].i3], vec3(0, 1, 0));
    EXPECT_EQ(uvs[triangles[1].i3], vec2(0.5f, 0));  // "vt 0.5": v defaults to 0
    EXPECT_EQ(uvs[triangles[3].i2], vec2(1, 0));
    EXPECT_EQ(normals[triangles[2].i1], vec3(0, 0, 1));
    EXPECT_EQ(normals[triangles[0].i1], vec3(0, 0, 0));  // this corner had no vn
    EXPECT_EQ(points[triangles[0].i2], vec3(1, 0, 0));
    EXPECT_EQ(info.mtllibs, std::vector<std::string>{"forms.mtl"});
    ASSERT_EQ(info.groups.size(), 1u);
    EXPECT_EQ(info.groups[0].name, "side");
    EXPECT_EQ(info.groups[0].count, 4);
    ASSERT_EQ(info.materials.size(), 1u);
    EXPECT_EQ(info.materials[0].name, "red");
    EXPECT_EQ(info.nLineStatements, 1);
    EXPECT_EQ(info.nPointStatements, 1);
}

// Negative indices count back from the latest element, and give the same mesh as absolute ones.
TEST(MeshIO, ObjNegativeIndices) {
    TempDir dir;
    std::string head = "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n";
    std::string relative = dir.Write("rel.obj", head + "f -3/-3/-1 -2/-2/-1 -1/-1/-1\nv 0 1 0\nf -4 -2 -1\n");
    std::string absolute = dir.Write("abs.obj", head + "f 1/1/1 2/2/1 3/3/1\nv 0 1 0\nf 1 3 4\n");
    MeshData a, b;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(relative, a, &error)) << error;
    ASSERT_TRUE(ReadAsciiObj(absolute, b, &error)) << error;
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.triangles, b.triangles);
    EXPECT_EQ(a.uvs, b.uvs);
    EXPECT_EQ(a.normals, b.normals);
    ASSERT_EQ(a.triangles.size(), 2u);
    EXPECT_EQ(a.points[a.triangles[1].i3], vec3(0, 1, 0));
}

// Sec 15.2: a vertex per distinct v/vt/vn triplet; attributes not asked for do not split vertices.
TEST(MeshIO, ObjDeduplicationCounts) {
    std::string cube = std::string(ABINITIO_SOURCE_DIR) + "/tests/data/cube_vtn.obj";
    std::vector<vec3> points, normals;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(cube, points, triangles, &normals, &uvs, &error)) << error;
    EXPECT_EQ(points.size(), 24u);
    EXPECT_EQ(triangles.size(), 12u);
    // each vertex keeps the normal of its face: the face normal computed from the points agrees
    for (const int3 &t : triangles) {
        vec3 n = TriangleNormal(points[t.i1], points[t.i2], points[t.i3]);
        for (int k = 0; k < 3; k++) EXPECT_EQ(normals[t[k]], n);
    }
    ASSERT_TRUE(ReadAsciiObj(cube, points, triangles, &normals, nullptr, &error)) << error;
    EXPECT_EQ(points.size(), 24u);  // 6 normals x 4 corners
    ASSERT_TRUE(ReadAsciiObj(cube, points, triangles, nullptr, &uvs, &error)) << error;
    EXPECT_EQ(points.size(), 20u);  // corners 1..8 with uvs 1..4: 20 distinct v/vt pairs in this file
    ASSERT_TRUE(ReadAsciiObj(cube, points, triangles, nullptr, nullptr, &error)) << error;
    EXPECT_EQ(points.size(), 8u);
    EXPECT_EQ(triangles.size(), 12u);
    EXPECT_TRUE(IsClosedManifold(triangles));
    // a points-only file is a point cloud
    TempDir dir;
    std::string cloud =
        dir.Write("cloud.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n");
    ASSERT_TRUE(ReadAsciiObj(cloud, points, triangles, &normals, &uvs, &error)) << error;
    EXPECT_EQ(points.size(), 8u);
    EXPECT_TRUE(triangles.empty());
    EXPECT_EQ(points[6], vec3(1, 1, 1));
}

// Polygons become fans (0,i,i+1).
TEST(MeshIO, ObjPolygonsFanSplit) {
    TempDir dir;
    std::string file = dir.Write("poly.obj",
                                 "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\n"
                                 "f 1 2 3 4\n"
                                 "f 1 2 3 4 5\n");
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(file, points, triangles, nullptr, nullptr, &error)) << error;
    std::vector<int3> expected = {{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
    EXPECT_EQ(triangles, expected);
    EXPECT_EQ(points.size(), 5u);
}

// CRLF, a final line without newline (the original lost its last character), and a huge line.
TEST(MeshIO, ObjLineEndingsAndLongLines) {
    TempDir dir;
    std::string crlf = dir.Write("crlf.obj", "v 0 0 0\r\nv 1 0 0\r\n\r\nv 0 1 0\r\nf 1 2 3\r\nv 0 0 12345");
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(crlf, points, triangles, nullptr, nullptr, &error)) << error;
    EXPECT_EQ(triangles.size(), 1u);
    std::string last = dir.Write("last.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3");
    ASSERT_TRUE(ReadAsciiObj(last, points, triangles, nullptr, nullptr, &error)) << error;
    EXPECT_EQ(triangles, std::vector<int3>{int3(0, 1, 2)});
    std::string cloud = dir.Write("cloud.obj", "v 0 0 12345");
    ASSERT_TRUE(ReadAsciiObj(cloud, points, triangles, nullptr, nullptr, &error)) << error;
    EXPECT_EQ(points, std::vector<vec3>{vec3(0, 0, 12345)});
    // one face line of 100,000 corners: no fixed buffers
    std::string big = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    for (int i = 0; i < 100000; i++) big += i % 2 ? " 2" : " 3";
    std::string longline = dir.Write("long.obj", "v 1 1 1\n" + big + "\n");
    ASSERT_TRUE(ReadAsciiObj(longline, points, triangles, nullptr, nullptr, &error)) << error;
    EXPECT_EQ(triangles.size(), 99998u);
}

// A UTF-16 file of ASCII text reads like the 8-bit one; with a UTF-8 mark too.
TEST(MeshIO, ObjUnicodeMarks) {
    TempDir dir;
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::string le = "\xFF\xFE", be = "\xFE\xFF";
    for (char c : text) le += c, le += '\0', be += '\0', be += c;
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::string error;
    for (const std::string &bytes : {le, be, "\xEF\xBB\xBF" + text}) {
        std::string file = dir.Write("u.obj", bytes);
        ASSERT_TRUE(ReadAsciiObj(file, points, triangles, nullptr, nullptr, &error)) << error;
        EXPECT_EQ(triangles.size(), 1u);
        EXPECT_EQ(points[1], vec3(1, 0, 0));
    }
}

// Malformed files fail with "file:line: problem", clear the outputs, and never throw.
TEST(MeshIO, ObjErrorsNameFileAndLine) {
    TempDir dir;
    struct Case {
        const char *name, *text;
        int line;
        const char *says;
    };
    const Case cases[] = {
        {"number.obj", "v 0 0 0\nv 1 x 0\n", 2, "malformed number 'x'"},
        {"plusexp.obj", "v 0 0 3.1+e2\n", 1, "malformed number"},
        {"msinf.obj", "v 0 0 1.#INF\n", 1, "malformed number"},
        {"nan.obj", "v 0 nan 0\n", 1, "not a finite number"},
        {"huge.obj", "v 0 1e999 0\n", 1, "out of range"},
        {"few.obj", "v 0 0\n", 1, "expected 3 numbers, found 2"},
        {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "index 0"},
        {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", 5, "vertex index 9 out of range"},
        {"relative.obj", "v 0 0 0\nf -1 -2 -3\n", 2, "relative vertex index -2"},
        {"uvrange.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", 5,
         "texture index 2 out of range"},
        {"normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", 4, "normal index 1 out of range"},
        {"twocorners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "face with 2 corners"},
        {"emptyface.obj", "v 0 0 0\nf\n", 2, "face with 0 corners"},
        {"badcorner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n", 4, "malformed texture index"},
        {"slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", 4, "malformed face corner"},
        {"bigindex.obj", "v 0 0 0\nv 1 0 0\nf 1 2 2000000000\n", 3, "out of range"},
        {"overflow.obj", "v 0 0 0\nv 1 0 0\nf 1 2 99999999999\n", 3, "malformed vertex index"},
        {"empty.obj", "", 0, "empty file"},
        {"novertices.obj", "# only a comment\nhello world\n", 0, "no vertices"},
    };
    for (const Case &c : cases) {
        std::string file = dir.Write(c.name, c.text);
        std::vector<vec3> points{vec3(9, 9, 9)}, normals;
        std::vector<vec2> uvs;
        std::vector<int3> triangles{int3(1, 2, 3)};
        std::string error;
        EXPECT_FALSE(ReadAsciiObj(file, points, triangles, &normals, &uvs, &error)) << c.name;
        EXPECT_TRUE(NamesFileAndLine(error, file, c.line)) << c.name << ": " << error;
        EXPECT_NE(error.find(c.says), std::string::npos) << c.name << ": " << error;
        EXPECT_TRUE(points.empty() && triangles.empty()) << c.name;
    }
    std::string error;
    std::vector<vec3> points;
    std::vector<int3> triangles;
    // bytes a string literal cannot hold: a NUL in text, and UTF-16 with a non-ASCII character
    std::string binary = dir.Write("binary.obj", std::string("v 0 0 0\n\x01\x02\0\x03garbage", 19));
    EXPECT_FALSE(ReadAsciiObj(binary, points, triangles, nullptr, nullptr, &error));
    EXPECT_TRUE(NamesFileAndLine(error, binary, 2)) << error;
    EXPECT_NE(error.find("binary data"), std::string::npos) << error;
    std::string utf16 = dir.Write("utf16.obj", std::string("\xFF\xFEv\0 \0\xE9\0", 8));
    EXPECT_FALSE(ReadAsciiObj(utf16, points, triangles, nullptr, nullptr, &error));
    EXPECT_NE(error.find("UTF-16"), std::string::npos) << error;
    std::string missing = (dir.path / "missing.obj").string();
    EXPECT_FALSE(ReadAsciiObj(missing, points, triangles, nullptr, nullptr, &error));
    EXPECT_TRUE(NamesFileAndLine(error, missing, 0)) << error;
    EXPECT_FALSE(ReadAsciiObj(dir.path.string(), points, triangles, nullptr, nullptr, &error));  // a folder
    EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
    EXPECT_FALSE(ReadAsciiObj(missing, points, triangles));  // no error pointer: still no crash
}

// Write then read gives back exactly the same arrays.
TEST(MeshIO, ObjRoundTrip) {
    TempDir dir;
    MeshData mesh;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> r(-1000, 1000);
    for (int i = 0; i < 500; i++) {
        mesh.points.push_back(vec3(r(rng), r(rng), r(rng) * 1e-7f));
        mesh.normals.push_back(normalize(vec3(r(rng), r(rng), r(rng))));
        mesh.uvs.push_back(vec2(r(rng) / 1000, r(rng) / 1000));
    }
    for (int i = 0; i < 498; i++) mesh.triangles.push_back(int3(i, i + 1, i + 2));
    std::string file = (dir.path / "round.obj").string(), error;
    ASSERT_TRUE(WriteAsciiObj(file, mesh, &error)) << error;
    MeshData back;
    ASSERT_TRUE(ReadAsciiObj(file, back, &error)) << error;
    EXPECT_EQ(back.points, mesh.points);
    EXPECT_EQ(back.normals, mesh.normals);
    EXPECT_EQ(back.uvs, mesh.uvs);
    EXPECT_EQ(back.triangles, mesh.triangles);
    // without normals and uvs
    ASSERT_TRUE(WriteAsciiObj(file, mesh.points, mesh.triangles, nullptr, nullptr, &error)) << error;
    ASSERT_TRUE(ReadAsciiObj(file, back, &error)) << error;
    EXPECT_EQ(back.points, mesh.points);
    EXPECT_TRUE(back.normals.empty() && back.uvs.empty());
}

// Writers replace a file whole or not at all, and leave no temporary file behind.
TEST(MeshIO, WritersAreAtomic) {
    TempDir dir;
    std::vector<vec3> points;
    std::vector<int3> triangles;
    Tetrahedron(points, triangles);
    std::string obj = dir.Write("keep.obj", "v 1 2 3\n"),
                stl = dir.Write("keep.stl", "solid x\nendsolid x\n"), error;
    std::vector<int3> bad = {int3(0, 1, 7)};
    EXPECT_FALSE(WriteAsciiObj(obj, points, bad, nullptr, nullptr, &error));
    EXPECT_NE(error.find("out of range"), std::string::npos) << error;
    EXPECT_FALSE(WriteSTL(stl, points, bad, true, &error));
    std::ifstream in(obj);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "v 1 2 3\n");  // untouched
    EXPECT_FALSE(WriteAsciiObj((dir.path / "no/such/folder/x.obj").string(), points, triangles, nullptr,
                               nullptr, &error));
    EXPECT_NE(error.find("no/such/folder/x.obj"), std::string::npos) << error;
    ASSERT_TRUE(WriteAsciiObj(obj, points, triangles, nullptr, nullptr, &error)) << error;
    ASSERT_TRUE(WriteSTL(stl, points, triangles, false, &error)) << error;
    int files = 0;
    for (auto &e : fs::directory_iterator(dir.path)) {
        files++;
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
    EXPECT_EQ(files, 2);
    std::vector<vec3> back;
    std::vector<int3> backTriangles;
    ASSERT_TRUE(ReadAsciiObj(obj, back, backTriangles, nullptr, nullptr, &error)) << error;
    ASSERT_EQ(backTriangles.size(), triangles.size());
    for (size_t t = 0; t < triangles.size(); t++)
        for (int k = 0; k < 3; k++) EXPECT_EQ(back[backTriangles[t][k]], points[triangles[t][k]]);
}

// ---------------------------------------------------------------- STL

// Binary and ASCII STL written from one mesh read back the same; the indexed read welds the points.
TEST(MeshIO, StlRoundTripAndWeld) {
    TempDir dir;
    std::vector<vec3> points;
    std::vector<int3> triangles;
    Torus(12, 8, points, triangles);
    std::string error;
    std::vector<vec3> binPoints, binNormals, ascPoints, ascNormals;
    for (bool binary : {true, false}) {
        std::string file = (dir.path / (binary ? "b.stl" : "a.stl")).string();
        ASSERT_TRUE(WriteSTL(file, points, triangles, binary, &error)) << error;
        auto &p = binary ? binPoints : ascPoints;
        auto &n = binary ? binNormals : ascNormals;
        ASSERT_TRUE(ReadSTL(file, p, n, &error)) << error;
        ASSERT_EQ(p.size(), triangles.size() * 3);
        for (size_t t = 0; t < triangles.size(); t++)
            for (int k = 0; k < 3; k++) EXPECT_EQ(p[3 * t + k], points[triangles[t][k]]);
        // the points alone (what `abinitio view` draws) are the same points in the same order
        std::vector<vec3> alone{vec3(9, 9, 9)};
        ASSERT_TRUE(ReadSTLPoints(file, alone, &error)) << error;
        EXPECT_EQ(alone, p) << (binary ? "binary" : "ASCII");
        std::vector<vec3> welded;
        std::vector<int3> indexed;
        ASSERT_TRUE(ReadSTL(file, welded, indexed, &error)) << error;
        EXPECT_EQ(welded.size(), points.size());
        EXPECT_EQ(indexed.size(), triangles.size());
        EXPECT_TRUE(IsClosedManifold(indexed));
        EXPECT_EQ(Genus(int(welded.size()), indexed), 1);
    }
    EXPECT_EQ(binPoints, ascPoints);  // shortest round-trip text: exact
    for (size_t i = 0; i < binNormals.size(); i++) EXPECT_LT(length(binNormals[i] - ascNormals[i]), 1e-6f);
}

// A binary file whose header starts with "solid" is still binary (the size decides).
TEST(MeshIO, StlBinaryHeaderStartingWithSolid) {
    TempDir dir;
    std::string bytes(84, ' ');
    std::memcpy(bytes.data(), "solid but binary", 16);
    uint32_t n = 1;
    std::memcpy(bytes.data() + 80, &n, 4);
    float rec[12] = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0};  // zero normal: computed instead
    bytes.append(reinterpret_cast<const char *>(rec), 48);
    bytes.append(2, '\0');
    std::string file = dir.Write("solid.stl", bytes), error;
    std::vector<vec3> points, normals;
    ASSERT_TRUE(ReadSTL(file, points, normals, &error)) << error;
    ASSERT_EQ(points.size(), 3u);
    EXPECT_EQ(points[1], vec3(1, 0, 0));
    EXPECT_EQ(normals[0], vec3(0, 0, 1));
    EXPECT_EQ(normals[2], vec3(0, 0, 1));
}

// Malformed STL files fail with a message naming the file.
TEST(MeshIO, StlErrors) {
    TempDir dir;
    struct Case {
        const char *name;
        std::string bytes;
        const char *says;
    };
    std::string header(80, 'x');
    auto count = [](uint32_t n) { return std::string(reinterpret_cast<const char *>(&n), 4); };
    float inf = INFINITY;
    std::string infRecord(50, '\0');
    std::memcpy(infRecord.data() + 12, &inf, 4);
    const Case cases[] = {
        {"empty.stl", "", "empty file"},
        {"short.stl", "abc", "too short"},
        {"truncated.stl", header + count(2) + std::string(60, '\0'), "needs 184 bytes"},
        {"hugecount.stl", header + count(0xFFFFFFFF) + std::string(50, '\0'), "4294967295 triangles"},
        {"zero.stl", header + count(0), "no triangles"},
        {"inf.stl", header + count(1) + infRecord, "non-finite"},
        {"four.stl",
         "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n",
         ":7: facet with more than 3"},
        {"two.stl",
         "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n",
         ":7: facet with 2 vertices"},
        {"word.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n",
         ":4: malformed number 'zero'"},
        {"open.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "ends inside a facet"},
        {"nofacets.stl", "solid a\nendsolid a\n", "no facets"},
        {"junk.stl", "solid a\nhello\n", ":2: unexpected 'hello'"},
    };
    for (const Case &c : cases) {
        std::string file = dir.Write(c.name, c.bytes), error;
        std::vector<vec3> points{vec3(1, 1, 1)}, normals;
        EXPECT_FALSE(ReadSTL(file, points, normals, &error)) << c.name;
        EXPECT_TRUE(NamesFileAndLine(error, file, 0)) << c.name << ": " << error;
        EXPECT_NE(error.find(c.says), std::string::npos) << c.name << ": " << error;
        EXPECT_TRUE(points.empty() && normals.empty()) << c.name;
        std::vector<int3> triangles;
        EXPECT_FALSE(ReadSTL(file, points, triangles, &error)) << c.name;
        // the points-only reader refuses the same files with the same words
        std::string pointsError;
        points = {vec3(1, 1, 1)};
        EXPECT_FALSE(ReadSTLPoints(file, points, &pointsError)) << c.name;
        EXPECT_EQ(pointsError, error) << c.name;
        EXPECT_TRUE(points.empty()) << c.name;
    }
}

// The shared ASCII/binary pairs of one model agree.
TEST(MeshIO, StlAsciiAndBinaryAgree) {
    REQUIRE_SHARED(assets);
    for (auto [ascii, binary] :
         {std::pair{"cube.stl", "cube_binary.stl"}, {"Spider_ascii.stl", "Spider_binary.stl"}}) {
        std::vector<vec3> ap, an, bp, bn;
        std::string error;
        ASSERT_TRUE(ReadSTL(assets + "/meshes/stl/" + ascii, ap, an, &error)) << error;
        ASSERT_TRUE(ReadSTL(assets + "/meshes/stl/" + binary, bp, bn, &error)) << error;
        ASSERT_EQ(ap.size(), bp.size()) << ascii;
        float worst = 0;
        for (size_t i = 0; i < ap.size(); i++)
            worst = std::max(worst, length(ap[i] - bp[i]) / std::max(1.f, length(bp[i])));
        EXPECT_LT(worst, 1e-5f) << ascii << " vs " << binary;
        std::vector<vec3> welded;
        std::vector<int3> triangles;
        ASSERT_TRUE(ReadSTL(assets + "/meshes/stl/" + binary, welded, triangles, &error)) << error;
        EXPECT_EQ(triangles.size() * 3, bp.size());
    }
    // the cube, welded, is a closed genus-0 surface with 8 corners
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadSTL(assets + "/meshes/stl/cube.stl", points, triangles, &error)) << error;
    EXPECT_EQ(points.size(), 8u);
    EXPECT_EQ(EulerCharacteristic(int(points.size()), triangles), 2);
    EXPECT_TRUE(IsClosedManifold(triangles));
    EXPECT_EQ(Genus(int(points.size()), triangles), 0);
}

// ---------------------------------------------------------------- topology

// Sec 15.4: V - E + F = 2 - 2G for a tetrahedron, a cube and a torus; open or misoriented meshes fail.
TEST(MeshIO, EulerCharacteristicAndGenus) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    Tetrahedron(points, triangles);
    EXPECT_EQ(EulerCharacteristic(4, triangles), 2);
    EXPECT_TRUE(IsClosedManifold(triangles));
    EXPECT_EQ(Genus(4, triangles), 0);
    std::vector<int3> open(triangles.begin(), triangles.end() - 1);
    EXPECT_EQ(EulerCharacteristic(4, open), 1);
    EXPECT_FALSE(IsClosedManifold(open));
    EXPECT_EQ(Genus(4, open), -1);
    std::vector<int3> flipped = triangles;
    std::swap(flipped[0].i1, flipped[0].i2);
    EXPECT_FALSE(IsClosedManifold(flipped));
    // two tetrahedra: two pieces of genus 0
    std::vector<int3> two = triangles;
    for (int3 t : triangles) two.push_back(t + int3(4, 4, 4));
    EXPECT_EQ(EulerCharacteristic(8, two), 4);
    EXPECT_EQ(Genus(8, two), 0);
    EXPECT_EQ(Genus(9, two), 0);  // an unused point changes nothing
    std::vector<vec3> tp;
    std::vector<int3> tt;
    Torus(10, 6, tp, tt);
    EXPECT_EQ(EulerCharacteristic(int(tp.size()), tt), 0);
    EXPECT_TRUE(IsClosedManifold(tt));
    EXPECT_EQ(Genus(int(tp.size()), tt), 1);
    // the cube fixture, read without splitting attributes
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(std::string(ABINITIO_SOURCE_DIR) + "/tests/data/cube_vtn.obj", points, triangles,
                             nullptr, nullptr, &error))
        << error;
    EXPECT_EQ(EulerCharacteristic(int(points.size()), triangles), 2);
    EXPECT_EQ(Genus(int(points.size()), triangles), 0);
}

// The real torus (tinyobjloader's catmark_torus_creases0.obj, all quads): chi 0, genus 1.
TEST(MeshIO, RealTorusHasGenusOne) {
    REQUIRE_SHARED(assets);
    std::vector<vec3> points;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    std::string error, file = assets + "/meshes/tinyobjloader/catmark_torus_creases0.obj";
    // its faces cite normal indices but the file has no normals: asking for normals must fail
    std::vector<vec3> normals;
    EXPECT_FALSE(ReadAsciiObj(file, points, triangles, &normals, &uvs, &error));
    EXPECT_NE(error.find("normal index"), std::string::npos) << error;
    ASSERT_TRUE(ReadAsciiObj(file, points, triangles, nullptr, &uvs, &error)) << error;
    EXPECT_EQ(triangles.size(), 64u);
    std::vector<int> remap;
    int n = WeldPoints(points, remap);
    std::vector<int3> welded = RemapTriangles(triangles, remap);
    EXPECT_EQ(n, 32);
    EXPECT_EQ(EulerCharacteristic(n, welded), 0);
    EXPECT_TRUE(IsClosedManifold(welded));
    EXPECT_EQ(Genus(n, welded), 1);
}

// GL_TRIANGLES_ADJACENCY order on a tetrahedron: every neighbour's far vertex is the one the
// triangle lacks; on a lone triangle, boundary edges repeat the triangle's own opposite vertex.
TEST(MeshIO, TriangleAdjacency) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    Tetrahedron(points, triangles);
    std::vector<int> adj = TriangleAdjacency(triangles);
    ASSERT_EQ(adj.size(), 24u);
    for (size_t t = 0; t < 4; t++) {
        const int3 &tri = triangles[t];
        int missing = 0 + 1 + 2 + 3 - tri.i1 - tri.i2 - tri.i3;
        for (int k = 0; k < 3; k++) {
            EXPECT_EQ(adj[6 * t + 2 * k], tri[k]);
            EXPECT_EQ(adj[6 * t + 2 * k + 1], missing);
        }
    }
    EXPECT_EQ(TriangleAdjacency({int3(4, 5, 6)}), (std::vector<int>{4, 6, 5, 4, 6, 5}));
    // a quad of two triangles: one shared edge, four boundary edges
    std::vector<int> quad = TriangleAdjacency({int3(0, 1, 2), int3(0, 2, 3)});
    EXPECT_EQ(quad, (std::vector<int>{0, 2, 1, 0, 2, 3, 0, 1, 2, 0, 3, 2}));
}

// Sec 15.6: on a planar grid with uv = (x, y), the U and V axes are the x and y axes.
TEST(MeshIO, TangentsOfPlanarGrid) {
    std::vector<vec3> points;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    int n = 5;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            points.push_back(vec3(i * 0.5f, j * 0.25f, 0));
            uvs.push_back(vec2(i * 0.5f, j * 0.25f));
        }
    for (int j = 0; j + 1 < n; j++)
        for (int i = 0; i + 1 < n; i++) {
            int a = j * n + i;
            triangles.push_back(int3(a, a + 1, a + n + 1));
            triangles.push_back(int3(a, a + n + 1, a + n));
        }
    std::vector<vec3> us, vs;
    SetTangents(points, uvs, triangles, us, vs);
    ASSERT_EQ(us.size(), points.size());
    for (size_t i = 0; i < points.size(); i++) {
        EXPECT_LT(length(us[i] - vec3(1, 0, 0)), 1e-5f) << i;
        EXPECT_LT(length(vs[i] - vec3(0, 1, 0)), 1e-5f) << i;
    }
    // uv = (y, -x) turns the axes: u increases along y, v along -x
    for (size_t i = 0; i < points.size(); i++) uvs[i] = vec2(points[i].y, -points[i].x);
    SetTangents(points, uvs, triangles, us, vs);
    EXPECT_LT(length(us[7] - vec3(0, 1, 0)), 1e-5f);
    EXPECT_LT(length(vs[7] - vec3(-1, 0, 0)), 1e-5f);
    // degenerate uvs add nothing: zero axes, not NaN
    std::vector<vec2> flat(points.size(), vec2(0.5f, 0.5f));
    SetTangents(points, flat, triangles, us, vs);
    EXPECT_EQ(us[3], vec3(0, 0, 0));
}

// ---------------------------------------------------------------- shared files

// Every file under tests/data/bad/ and the shared bad/ (any type) read by both readers: no crash, and each
// failure names the file. The clearly malformed ones must fail, the merely unusual ones must succeed.
TEST(MeshIO, BadFilesNeverCrash) {
    const std::map<std::string, bool> objExpected = {
        {"assimp/invalid/empty.obj", false},
        {"assimp/invalid/malformed.obj", false},   // index 12 of 8
        {"assimp/invalid/malformed2.obj", false},  // an empty "f"
        {"assimp/OBJ/number_formats.obj", false},  // "3.1+e2"
        {"tinyobjloader-models/invalid-face-definition.obj", false},
        {"tinyobjloader-models/invalid-relative-texture-index.obj", false},
        {"tinyobjloader-models/invalid-relative-vertex-index.obj", false},
        {"tinyobjloader-models/issue-140-zero-face-idx.obj", false},
        {"tinyobjloader-models/test-nan.obj", false},                     // nan and inf coordinates
        {"tinyobjloader-models/smoothing-group-two-squares.obj", false},  // cites normals it lacks
        {"assimp/OBJ/box_UTF16BE.obj", true},
        {"assimp/OBJ/box_longline.obj", true},
        {"assimp/OBJ/box_without_lineending.obj", true},
        {"assimp/OBJ/cube_mtllib_after_g.obj", true},
        {"assimp/OBJ/point_cloud.obj", true},
        {"assimp/OBJ/testline.obj", true},
        {"assimp/OBJ/testpoints.obj", true},
        {"assimp/OBJ/multiple_spaces.obj", true},
        {"tinyobjloader-models/cube-vertex-w-component.obj", true},
        {"tinyobjloader-models/leading-decimal-dot-issue-201.obj", true},
        {"tinyobjloader-models/issue-161-inconsistent-f.obj", true},
        {"gz-common/blender_pbr.obj", true},
    };
    const std::map<std::string, bool> stlExpected = {
        {"assimp/STL/triangle.stl", true},
        {"assimp/STL/formatDetection", true},
        {"assimp/STL/triangle_with_two_solids.stl", true},
        {"assimp/STL/triangle_with_empty_solid.stl", true},
        {"assimp/invalid/empty.obj", false},
        {"skimage/truncated.jpg", false},
    };
    // The repository's copies (each expected file among them), and the whole shared folder, with its
    // larger files, when it lies beside the checkout.
    std::vector<std::string> folders{std::string(ABINITIO_SOURCE_DIR) + "/tests/data/bad"};
    if (!SharedAssets().empty()) folders.push_back(SharedAssets() + "/bad");
    for (const std::string &bad : folders) {
        int files = 0, checked = 0;
        for (auto &entry : fs::recursive_directory_iterator(bad)) {
            if (!entry.is_regular_file() || entry.path().parent_path().filename() == "licenses") continue;
            files++;
            std::string file = entry.path().string(), rel = fs::relative(entry.path(), bad).string();
            for (bool obj : {true, false}) {
                std::string error;
                bool ok;
                if (obj) {
                    MeshData mesh;
                    ObjInfo info;
                    ok = ReadAsciiObj(file, mesh, &error, &info);
                } else {
                    std::vector<vec3> points, normals;
                    ok = ReadSTL(file, points, normals, &error);
                }
                if (!ok) {
                    EXPECT_EQ(error.rfind(file + ":", 0), 0u) << rel << ": " << error;
                }
                auto &expected = obj ? objExpected : stlExpected;
                auto it = expected.find(rel);
                if (it != expected.end()) {
                    checked++;
                    EXPECT_EQ(ok, it->second) << (obj ? "OBJ " : "STL ") << rel << ": " << error;
                }
            }
        }
        // Every expected file present was checked; the repository has all but blender_pbr.obj (351 KiB).
        int present = 0;
        for (const auto *expected : {&objExpected, &stlExpected})
            for (const auto &entry : *expected) present += fs::exists(bad + "/" + entry.first);
        EXPECT_EQ(checked, present) << bad;
        EXPECT_EQ(present, int(objExpected.size() + stlExpected.size()) - (bad == folders[0] ? 1 : 0)) << bad;
        EXPECT_GT(files, 30) << bad;
    }
}

// The real meshes read, with the triangle counts the files' faces give after fan splitting.
TEST(MeshIO, RealMeshesRead) {
    REQUIRE_SHARED(assets);
    const std::pair<const char *, size_t> meshes[] = {
        {"spot/spot_triangulated.obj", 5856},
        {"spot/spot_quadrangulated.obj", 5856},
        {"spot/spot_control_mesh.obj", 372},
        {"spider/spider.obj", 1368},
        {"mori_knob/testObj.obj", 11970},
        {"blub/fish_low_resolution.obj", 1886},
        {"blub/fish_control_mesh.obj", 220},
        {"common-3d-test-models/stanford-bunny.obj", 69451},
        {"common-3d-test-models/teapot.obj", 6320},
        {"tinyobjloader/cornell_box.obj", 36},
        {"tinyobjloader/cube.obj", 12},
    };
    for (auto [name, nTriangles] : meshes) {
        MeshData mesh;
        ObjInfo info;
        std::string error;
        ASSERT_TRUE(ReadAsciiObj(assets + "/meshes/" + name, mesh, &error, &info)) << error;
        EXPECT_EQ(mesh.triangles.size(), nTriangles) << name;
    }
    // spot is a closed genus-0 surface once its uv seams are welded
    MeshData spot;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(assets + "/meshes/spot/spot_triangulated.obj", spot, &error)) << error;
    std::vector<int> remap;
    int n = WeldPoints(spot.points, remap);
    EXPECT_EQ(n, 2930);
    EXPECT_EQ(Genus(n, RemapTriangles(spot.triangles, remap)), 0);
    // the spider names its groups and its material library
    ObjInfo info;
    MeshData spider;
    ASSERT_TRUE(ReadAsciiObj(assets + "/meshes/spider/spider.obj", spider, &error, &info)) << error;
    EXPECT_EQ(info.mtllibs, std::vector<std::string>{"spider.mtl"});
    EXPECT_GE(info.groups.size(), 10u);
    EXPECT_GE(info.materials.size(), 5u);
}

#ifdef ABINITIO_HAVE_TINYOBJLOADER
// tinyobjloader as an oracle: its polygons, fan-split here as ours are, give the same triangles with
// the same corner positions, uvs and normals, and as many distinct corner triplets as we have vertices.
TEST(MeshIO, AgreesWithTinyObjLoader) {
    REQUIRE_SHARED(assets);
    const char *meshes[] = {"spot/spot_triangulated.obj",    "spot/spot_quadrangulated.obj",
                            "spot/spot_control_mesh.obj",    "spider/spider.obj",
                            "mori_knob/testObj.obj",         "blub/fish_low_resolution.obj",
                            "blub/fish_control_mesh.obj",    "common-3d-test-models/teapot.obj",
                            "tinyobjloader/cornell_box.obj", "tinyobjloader/cube.obj"};
    for (const char *name : meshes) {
        std::string file = assets + "/meshes/" + name, error;
        MeshData mesh;
        ASSERT_TRUE(ReadAsciiObj(file, mesh, &error)) << error;
        tinyobj::ObjReaderConfig config;
        config.triangulate = false;  // it splits quads along the shorter diagonal; we fan convex ones
        config.mtl_search_path = fs::path(file).parent_path().string();
        tinyobj::ObjReader reader;
        ASSERT_TRUE(reader.ParseFromFile(file, config)) << reader.Error();
        const tinyobj::attrib_t &attrib = reader.GetAttrib();
        // its shapes follow the file's order of groups, so concatenated they are the file's faces in order
        std::vector<tinyobj::index_t> corners;
        for (const auto &shape : reader.GetShapes()) {
            size_t first = 0;
            for (auto nv : shape.mesh.num_face_vertices) {
                // split as the reader splits polygons (fans, or ear clipping where concave)
                std::vector<vec3> polygon;
                std::vector<int> ring;
                for (size_t i = 0; i < nv; i++) {
                    polygon.push_back(
                        vec3(&attrib.vertices[3 * size_t(shape.mesh.indices[first + i].vertex_index)]));
                    ring.push_back(int(i));
                }
                for (int3 t : TriangulatePolygon(polygon, ring))
                    for (int c : {t.i1, t.i2, t.i3}) corners.push_back(shape.mesh.indices[first + c]);
                first += nv;
            }
        }
        ASSERT_EQ(corners.size(), mesh.triangles.size() * 3) << name;
        std::set<std::tuple<int, int, int>> distinct;
        for (auto &c : corners) distinct.insert({c.vertex_index, c.texcoord_index, c.normal_index});
        EXPECT_EQ(distinct.size(), mesh.points.size()) << name;
        int bad = 0;
        for (size_t i = 0; i < corners.size(); i++) {
            const tinyobj::index_t &c = corners[i];
            int v = mesh.triangles[i / 3][int(i % 3)];
            bool same = mesh.points[v] == vec3(&attrib.vertices[3 * size_t(c.vertex_index)]);
            if (c.texcoord_index >= 0)
                same &= mesh.uvs[v] == vec2(&attrib.texcoords[2 * size_t(c.texcoord_index)]);
            if (c.normal_index >= 0)
                same &= mesh.normals[v] == vec3(&attrib.normals[3 * size_t(c.normal_index)]);
            if (!same && bad++ < 3)
                ADD_FAILURE() << name << ": corner " << i << " differs from tinyobjloader's";
        }
        EXPECT_EQ(bad, 0) << name;
    }
}
#endif
