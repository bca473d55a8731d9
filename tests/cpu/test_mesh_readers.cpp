// Tests of the fast mesh readers' parts (issue #8): the number parsers of ParseNumber.h against strtof
// and strtol on random text, the OBJ reader with piece boundaries everywhere, what it does not parse,
// its vertex table under many triplets of one point, and the STL weld against WeldPoints.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "TempDir.h"
#include "abinitio/MeshIO.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/ObjReader.h"
#include "abinitio/ParseNumber.h"

using namespace abinitio;
namespace fs = std::filesystem;

namespace {

using abinitio::test::TempDir;  // TempDir.h

// Text with the 16 readable bytes after it that the parsers may look at (as the readers' buffers have).
std::string Padded(const std::string &text) { return text + std::string(16, '\0'); }

// How many floats lie strictly between a and b, plus one (0 when equal): the distance in ulps.
int64_t UlpDistance(float a, float b) {
    auto key = [](float f) {
        int32_t i = std::bit_cast<int32_t>(f);
        return i < 0 ? int64_t(INT32_MIN) - i : int64_t(i);  // monotonic in f, -0 beside +0
    };
    return std::llabs(key(a) - key(b));
}

// A random decimal: up to `digits` significant digits, a point anywhere (or none), maybe an exponent.
std::string RandomDecimal(std::mt19937 &rng, int digits) {
    std::uniform_int_distribution<int> digit(0, 9), count(1, digits), coin(0, 3), expo(-30, 30);
    std::string s = coin(rng) == 0 ? "-" : coin(rng) == 0 ? "+" : "";
    int n = count(rng), point = std::uniform_int_distribution<int>(0, n)(rng);
    for (int i = 0; i < n; i++) {
        if (i == point && coin(rng)) s += '.';
        s += char('0' + digit(rng));
    }
    if (coin(rng) == 0) s += (coin(rng) ? "e" : "E") + std::to_string(expo(rng));
    return s;
}

}  // namespace

// The fast float parser gives strtof's float exactly (so within 1 ulp of strtod's double rounded, the
// issue's bound), declines rarely on numbers as files write them, and never misreads one it takes.
TEST(MeshReaders, FloatFastPathIsExactlyStrtof) {
    std::mt19937 rng(8);
    int taken = 0, declined = 0, wrong = 0;
    for (int i = 0; i < 400000; i++) {
        std::string text = RandomDecimal(rng, i % 2 ? 9 : 19);
        std::string padded = Padded(text);
        float fast = 0;
        const char *end = ParseFloatFast(padded.c_str(), fast);
        if (!end) {
            declined++;
            continue;
        }
        taken++;
        char *strEnd = nullptr;
        float exact = std::strtof(text.c_str(), &strEnd);
        double wide = std::strtod(text.c_str(), nullptr);
        bool same = std::memcmp(&fast, &exact, 4) == 0 && end - padded.c_str() == strEnd - text.c_str();
        if ((!same || UlpDistance(fast, float(wide)) > 1) && wrong++ < 5)
            ADD_FAILURE() << text << ": strtof " << exact << ", fast " << fast;
    }
    EXPECT_EQ(wrong, 0);
    // forms such as "%.6f" and "%.9g" are nearly always taken; 19-digit and e+-30 ones are often not
    EXPECT_GT(taken, 200000) << declined;
    // the number a typical file holds, taken
    float f = 0;
    std::string typical = Padded("-0.734521 ");
    ASSERT_NE(ParseFloatFast(typical.c_str(), f), nullptr);
    EXPECT_EQ(f, -0.734521f);
}

// Decimals on or next to the midpoint between two floats: the double rounding there would be wrong,
// so the fast path must decline them or still agree with strtof.
TEST(MeshReaders, FloatFastPathNearMidpoints) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> r(1e-3f, 1e6f);
    int wrong = 0;
    for (int i = 0; i < 20000; i++) {
        float a = r(rng), b = std::nextafter(a, INFINITY);
        double mid = (double(a) + double(b)) / 2;
        for (double x : {mid, std::nextafter(mid, 0.0), std::nextafter(mid, 1e300)}) {
            char buf[40];
            std::snprintf(buf, sizeof(buf), "%.*g", 13 + i % 5, x);  // 13..17 digits
            std::string padded = Padded(buf);
            float fast = 0;
            if (!ParseFloatFast(padded.c_str(), fast)) continue;
            float exact = std::strtof(buf, nullptr);
            if (fast != exact && wrong++ < 5)
                ADD_FAILURE() << buf << ": strtof " << exact << ", fast " << fast;
        }
    }
    EXPECT_EQ(wrong, 0);
}

// What the fast float path declines, for std::from_chars and its messages to handle.
TEST(MeshReaders, FloatFastPathDeclines) {
    for (const char *text : {"", "-", "+", ".", "e5", "1e", "1e+", "nan", "inf", "12345678901234567890",
                             "1e23", "1e-23", "0.00000000000000000000001"}) {
        std::string padded = Padded(text);
        float f = 0;
        EXPECT_EQ(ParseFloatFast(padded.c_str(), f), nullptr) << text;
    }
    // these read as a number that ends before the junk, which the reader then sees is no blank
    for (auto [text, length] : {std::pair{"1.#INF", 2}, {"0x10", 1}, {"3.1+e2", 3}}) {
        std::string padded = Padded(text);
        float f = 0;
        EXPECT_EQ(ParseFloatFast(padded.c_str(), f), padded.c_str() + length) << text;
    }
}

// The fast int parser agrees with strtol on up to 9 digits and declines longer ones.
TEST(MeshReaders, IntFastPathMatchesStrtol) {
    std::mt19937 rng(10);
    std::uniform_int_distribution<int> len(1, 12), digit(0, 9), sign(0, 2);
    for (int i = 0; i < 100000; i++) {
        std::string text = sign(rng) == 0 ? "-" : sign(rng) == 0 ? "+" : "";
        int n = len(rng);
        for (int k = 0; k < n; k++) text += char('0' + digit(rng));
        std::string padded = Padded(text + "/");
        int value = 0;
        const char *end = ParseIntFast(padded.c_str(), value);
        if (n > 9) {
            EXPECT_EQ(end, nullptr) << text;
            continue;
        }
        ASSERT_NE(end, nullptr) << text;
        EXPECT_EQ(*end, '/') << text;
        EXPECT_EQ(value, int(std::strtol(text.c_str(), nullptr, 10))) << text;
    }
}

// Every piece size gives the same mesh or the same message, line number included: lines are cut at
// every possible place, and lines longer than a piece make it grow.
TEST(MeshReaders, ObjPieceBoundariesEverywhere) {
    TempDir dir;
    std::string good =
        "# a comment longer than the smallest pieces, to be skipped whole\r\n"
        "mtllib a.mtl\nv 0 0 0\nv 1.5 0 0 1\nv 1 1 0\nv 0 1 0.25\nvt 0 0\nvt 1 0\nvt 1 1\n"
        "vn 0 0 1\ng top\nusemtl red\nf 1/1/1 2/2/1 3/3/1 4/1/1\nf -4//-1 -3//-1 -2//-1\n"
        "v 2 2 2\nf 1 2 5";  // no newline at the end
    std::string bad = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\nf 1 2 x\n";
    std::string nul = std::string("v 0 0 0\nv 1 0 0\n# fine\nv 0 1 0 \0\n", 33);
    std::string files[3] = {dir.Write("good.obj", good), dir.Write("bad.obj", bad),
                            dir.Write("nul.obj", nul)};
    MeshData whole[3];
    ObjInfo wholeInfo;
    std::string wholeError[3];
    bool ok[3];
    for (int f = 0; f < 3; f++)
        ok[f] = ReadObjInPieces(files[f], whole[f].points, whole[f].triangles, &whole[f].normals,
                                &whole[f].uvs, &wholeError[f], f == 0 ? &wholeInfo : nullptr, 1 << 20);
    ASSERT_TRUE(ok[0]) << wholeError[0];
    EXPECT_EQ(whole[0].triangles.size(), 4u);
    EXPECT_EQ(wholeInfo.groups.size(), 1u);
    ASSERT_FALSE(ok[1]);
    EXPECT_NE(wholeError[1].find("bad.obj:6: malformed vertex index 'x'"), std::string::npos)
        << wholeError[1];
    ASSERT_FALSE(ok[2]);
    EXPECT_NE(wholeError[2].find("nul.obj:4: binary data"), std::string::npos) << wholeError[2];
    for (size_t piece = 1; piece <= good.size() + 1; piece++) {
        for (int f = 0; f < 3; f++) {
            MeshData m;
            ObjInfo info;
            std::string error;
            bool read = ReadObjInPieces(files[f], m.points, m.triangles, &m.normals, &m.uvs, &error,
                                        f == 0 ? &info : nullptr, piece);
            ASSERT_EQ(read, ok[f]) << "piece " << piece << ": " << error;
            EXPECT_EQ(error, wholeError[f]) << "piece " << piece;
            EXPECT_EQ(m.points, whole[f].points) << "piece " << piece;
            EXPECT_EQ(m.triangles, whole[f].triangles) << "piece " << piece;
            EXPECT_EQ(m.normals, whole[f].normals) << "piece " << piece;
            EXPECT_EQ(m.uvs, whole[f].uvs) << "piece " << piece;
            if (f == 0) {
                EXPECT_EQ(info.mtllibs, wholeInfo.mtllibs) << "piece " << piece;
            }
        }
    }
}

// A file of several MB (so its counts are estimated and its arrays reserved) reads the same in the
// default pieces as in one piece.
TEST(MeshReaders, ObjLargeFileAcrossPieces) {
    TempDir dir;
    std::string text;
    constexpr int n = 300;  // a 300 x 300 grid: about 6 MB of text
    char line[96];
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++) {
            std::snprintf(line, sizeof(line), "v %.6f %.6f %.6f\nvt %.5f %.5f\n", i / double(n),
                          j / double(n), std::sin(i * 0.1) * 0.01, i / double(n), j / double(n));
            text += line;
        }
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            std::snprintf(line, sizeof(line), "f %d/%d %d/%d %d/%d %d/%d\n", a, a, b, b, c, c, d, d);
            text += line;
        }
    std::string file = dir.Write("grid.obj", text), error;
    ASSERT_GT(text.size(), 4 * kObjPieceBytes);
    MeshData pieces, whole;
    ASSERT_TRUE(ReadAsciiObj(file, pieces, &error)) << error;
    ASSERT_TRUE(ReadObjInPieces(file, whole.points, whole.triangles, &whole.normals, &whole.uvs, &error,
                                nullptr, text.size() + 1))
        << error;
    EXPECT_EQ(pieces.points.size(), size_t((n + 1) * (n + 1)));
    EXPECT_EQ(pieces.triangles.size(), size_t(2 * n * n));
    EXPECT_EQ(pieces.points, whole.points);
    EXPECT_EQ(pieces.uvs, whole.uvs);
    EXPECT_EQ(pieces.triangles, whole.triangles);
    vec3 c = pieces.points[size_t(pieces.triangles[0].i3)];  // the first face's third corner: i = j = 1
    EXPECT_NEAR(c.x, 1.0 / n, 1e-6);
    EXPECT_NEAR(c.y, 1.0 / n, 1e-6);
    EXPECT_NEAR(c.z, std::sin(0.1) * 0.01, 1e-6);
}

// vt and vn lines that were not asked for are counted (relative indices count them) but not parsed.
TEST(MeshReaders, ObjUnwantedAttributesAreNotParsed) {
    TempDir dir;
    std::string file = dir.Write("junk.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt not a number\nvn 0 0 1\n"
                                 "f 1/-1/-1 2/-1/-1 3/-1/-1\n");
    std::vector<vec3> points, normals;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    std::string error;
    ASSERT_TRUE(ReadAsciiObj(file, points, triangles, &normals, nullptr, &error)) << error;
    ASSERT_EQ(normals.size(), 3u);
    EXPECT_EQ(normals[2], vec3(0, 0, 1));
    EXPECT_FALSE(ReadAsciiObj(file, points, triangles, &normals, &uvs, &error));
    EXPECT_NE(error.find("junk.obj:4: malformed number 'not'"), std::string::npos) << error;
}

// One point with thousands of uvs makes one long run of probes in a table ordered by point: the
// table turns to a scattering hash and still finds every triplet once.
TEST(MeshReaders, ObjManyTripletsOfOnePoint) {
    TempDir dir;
    std::string text = "v 0 0 0\nv 1 0 0\n";
    constexpr int n = 5000;
    for (int i = 0; i < n; i++) text += "vt " + std::to_string(i) + " 0\n";
    for (int i = 1; i + 1 <= n; i++)
        text += "f 1/" + std::to_string(i) + " 2/" + std::to_string(i) + " 1/" + std::to_string(i + 1) + "\n";
    std::string file = dir.Write("fan.obj", text), error;
    std::vector<vec3> points;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    ASSERT_TRUE(ReadAsciiObj(file, points, triangles, nullptr, &uvs, &error)) << error;
    EXPECT_EQ(points.size(), size_t(2 * n - 1));  // (1, i) for every i, (2, i) for all but the last
    ASSERT_EQ(triangles.size(), size_t(n - 1));
    for (int i = 0; i + 1 < n; i++) {
        EXPECT_EQ(uvs[triangles[i].i1], vec2(float(i), 0));
        EXPECT_EQ(uvs[triangles[i].i3], vec2(float(i + 1), 0));
        EXPECT_EQ(points[triangles[i].i2], vec3(1, 0, 0));
    }
}

// The weld as the binary STL is read gives what WeldPoints gives on the triangle soup: across read
// pieces, with 0 and -0 as one point, numbered in order of first sight, and ASCII STL alike; and a
// non-finite number far into the file is named by its triangle.
TEST(MeshReaders, StlWeldMatchesWeldPoints) {
    TempDir dir;
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> pick(0, 2999);
    std::vector<vec3> pool;
    for (int i = 0; i < 3000; i++) pool.push_back(vec3(float(i % 17), float(i / 17), i % 5 ? 0.0f : -0.0f));
    pool[7].z = -0.0f, pool[8] = vec3(pool[7].x, pool[7].y, 0.0f);  // bitwise different, equal: one point
    constexpr uint32_t n = 10000;                                   // more than two read pieces
    std::string bytes(80, 'x');
    bytes.append(reinterpret_cast<const char *>(&n), 4);
    std::vector<vec3> soup;
    for (uint32_t t = 0; t < n; t++) {
        float rec[12] = {0, 0, 1};
        for (int k = 0; k < 3; k++) {
            vec3 p = pool[size_t(pick(rng))];
            std::memcpy(rec + 3 + 3 * k, &p, 12);
            soup.push_back(p);
        }
        bytes.append(reinterpret_cast<const char *>(rec), 48);
        bytes.append(2, '\0');
    }
    std::string file = dir.Write("soup.stl", bytes), error;
    std::vector<vec3> points;
    std::vector<int3> triangles;
    ASSERT_TRUE(ReadSTL(file, points, triangles, &error)) << error;
    std::vector<int> remap;
    int distinct = WeldPoints(soup, remap);
    EXPECT_EQ(int(points.size()), distinct);
    ASSERT_EQ(triangles.size(), size_t(n));
    for (uint32_t t = 0; t < n; t++)
        for (int k = 0; k < 3; k++) {
            EXPECT_EQ(points[triangles[t][k]], soup[3 * t + k]);
            EXPECT_EQ(triangles[t][k], remap[3 * t + k]);  // numbered in order of first sight, as WeldPoints
        }
    // the same soup as ASCII STL (read whole, welded after): the same numbering
    std::vector<int3> identity;
    for (int t = 0; t < int(n); t++) identity.push_back(int3(3 * t, 3 * t + 1, 3 * t + 2));
    std::string ascii = (dir.path / "soup_ascii.stl").string();
    ASSERT_TRUE(WriteSTL(ascii, soup, identity, false, &error)) << error;
    std::vector<vec3> asciiPoints;
    std::vector<int3> asciiTriangles;
    ASSERT_TRUE(ReadSTL(ascii, asciiPoints, asciiTriangles, &error)) << error;
    EXPECT_EQ(asciiPoints, points);
    EXPECT_EQ(asciiTriangles, triangles);
    // a NaN in triangle 9000, past the first pieces
    float nan = NAN;
    std::memcpy(bytes.data() + 84 + 50 * 8999 + 20, &nan, 4);
    file = dir.Write("nan.stl", bytes);
    EXPECT_FALSE(ReadSTL(file, points, triangles, &error));
    EXPECT_NE(error.find("triangle 9000 has a non-finite number"), std::string::npos) << error;
    EXPECT_TRUE(points.empty() && triangles.empty());
}
