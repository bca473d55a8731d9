// abinitio view's choices for speed: --samples is parsed and refused when malformed, the default sample
// count follows the mesh's size, and the picture of a small mesh is what it was before those choices
// (tests/data/view-spot-*.png were rendered by the tool before them: welded STL, V-E+F before the frame).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>

#include "../Harness.h"
#include "abinitio/Mesh.h"
#include "abinitio/MeshIO.h"

namespace abinitio::test {
namespace {

struct Result {
    int code;
    std::string output;  // stdout and stderr together
};

// Runs the tool with arguments through the shell.
Result Tool(const std::string &args) {
    std::string command = std::string(ABINITIO_TOOL) + " " + args + " 2>&1";
    Result r{-1, ""};
    FILE *pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof(buffer), pipe)) > 0;) r.output.append(buffer, n);
    int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

// The picture `abinitio view mesh options` writes (empty, with a test failure, if it fails).
Image View(const std::string &mesh, const std::string &options) {
    static int n = 0;
    std::string out = OutputDir() + "/view-options-" + std::to_string(n++) + ".png", error;
    Result r = Tool("view " + mesh + " " + options + " --out " + out);
    Image image;
    EXPECT_EQ(r.code, 0) << r.output;
    if (r.code == 0) {
        EXPECT_TRUE(ReadImage(out, image, &error)) << error;
    }
    return image;
}

// The number of pixels that differ at all between two pictures of the same size.
double DifferentPixels(const Image &a, const Image &b) {
    ImageDiff diff = CompareImages(a, b, 0);
    EXPECT_TRUE(diff.sameSize);
    return diff.failingFraction * a.width * a.height;
}

std::string Spot() { return std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/spot/spot_triangulated.obj"; }

// Spot as a binary STL, written once into the test output folder.
std::string SpotStl() {
    static std::string stl;
    if (stl.empty()) {
        MeshData spot;
        std::string error, file = OutputDir() + "/view-spot.stl";
        EXPECT_TRUE(ReadAsciiObj(Spot(), spot, &error)) << error;
        EXPECT_TRUE(WriteSTL(file, spot.points, spot.triangles, true, &error)) << error;
        stl = file;
    }
    return stl;
}

TEST(ViewOptions, SamplesMustBeACountFrom0To64) {
    for (const char *bad : {"abc", "4x", "-1", "65", "''"}) {
        Result r = Tool("view " + Spot() + " --samples " + bad + " --out " + OutputDir() + "/never.png");
        EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
        EXPECT_NE(r.output.find("bad --samples"), std::string::npos) << bad << ": " << r.output;
    }
    Result r = Tool("view " + Spot() + " --samples");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--samples needs a value"), std::string::npos) << r.output;
    r = Tool("view --help");
    EXPECT_NE(r.output.find("--samples N"), std::string::npos) << r.output;
}

// A small mesh is multisampled 4x by default: --samples 4 changes nothing, --samples 0 its edges.
TEST(ViewOptions, SmallMeshDefaultsToFourSamples) {
    Image byDefault = View(Spot(), "--size 96x96"), four = View(Spot(), "--size 96x96 --samples 4"),
          none = View(Spot(), "--size 96x96 --samples 0");
    ASSERT_FALSE(byDefault.Empty() || four.Empty() || none.Empty());
    EXPECT_EQ(DifferentPixels(byDefault, four), 0);
    EXPECT_GT(DifferentPixels(byDefault, none), 50) << "--samples 0 did not turn multisampling off";
}

// Above 200000 triangles the default is no multisampling, which would cost about a second per million.
TEST(ViewOptions, BigMeshDefaultsToNoMultisampling) {
    // a 317 x 317 grid of quads, slightly domed: 2 * 317 * 317 = 200978 triangles
    const int n = 317;
    std::vector<vec3> points;
    std::vector<int3> triangles;
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++) {
            float x = float(i) / n - .5f, y = float(j) / n - .5f;
            points.push_back(vec3(x, y, .3f * std::cos(2 * x) * std::cos(2 * y)));
        }
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            int a = j * (n + 1) + i;
            triangles.push_back(int3(a, a + 1, a + n + 2));
            triangles.push_back(int3(a, a + n + 2, a + n + 1));
        }
    std::string stl = OutputDir() + "/view-big.stl", error;
    ASSERT_TRUE(WriteSTL(stl, points, triangles, true, &error)) << error;
    Image byDefault = View(stl, "--size 64x64"), none = View(stl, "--size 64x64 --samples 0"),
          four = View(stl, "--size 64x64 --samples 4");
    ASSERT_FALSE(byDefault.Empty() || four.Empty() || none.Empty());
    EXPECT_EQ(DifferentPixels(byDefault, none), 0);
    EXPECT_GT(DifferentPixels(byDefault, four), 20) << "--samples 4 did not turn multisampling on";
}

// The pictures of a small OBJ and a small STL (label included) are those rendered before view skipped
// welding and deferred V-E+F: same triangles, same shading, same label.
TEST(ViewOptions, SmallMeshPictureIsUnchanged) {
    struct Case {
        std::string mesh, reference;
    } cases[] = {{Spot(), "view-spot-obj.png"}, {SpotStl(), "view-spot-stl.png"}};
    for (const Case &c : cases) {
        Image actual = View(c.mesh, "--size 128x128"), expected;
        std::string error, path = std::string(ABINITIO_SOURCE_DIR) + "/tests/data/" + c.reference;
        ASSERT_TRUE(ReadImage(path, expected, &error)) << error;
        ImageDiff diff = CompareImages(actual, expected, 16);  // 16: other Mesa/LLVM versions
        ASSERT_TRUE(diff.sameSize) << c.reference;
        EXPECT_LT(diff.failingFraction, .002) << c.reference << ": " << diff.failingFraction * 100 << "% off";
        WritePNG(OutputDir() + "/actual-" + c.reference, actual);
    }
}

}  // namespace
// An OBJ of points alone (a scanner's point cloud) is shown as dots, in the points' colour, where the
// mesh reader alone refuses it ("no triangles"); the dots lie on the ring the points make.
TEST(ViewOptions, PointCloudIsDrawnAsDots) {
    std::string file = OutputDir() + "/ring-cloud.obj";
    {
        std::FILE *f = std::fopen(file.c_str(), "w");
        ASSERT_NE(f, nullptr);
        for (int i = 0; i < 360; i++)
            std::fprintf(f, "v %g %g 0\n", std::cos(i * M_PI / 180), std::sin(i * M_PI / 180));
        std::fclose(f);
    }
    Image image = View(file, "--size 128x128");
    ASSERT_FALSE(image.Empty());
    int dots = 0, centre = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            const uint8_t *p = image.At(x, y);
            bool dot = std::abs(p[0] - 191) < 8 && std::abs(p[1] - 199) < 8 && std::abs(p[2] - 217) < 8;
            dots += dot;
            centre += dot && std::hypot(x - 64, y - 64) < 10;
        }
    EXPECT_GT(dots, 200);  // 360 points, 4 pixels wide, overlapping along the ring
    EXPECT_EQ(centre, 0);  // nothing in the middle of the ring
    MeshData data;
    std::string error;
    EXPECT_FALSE(ReadMeshFile(file, data, {}, &error));  // a mesh reader still asks for faces
    EXPECT_NE(error.find("no triangles"), std::string::npos) << error;
}

}  // namespace abinitio::test
