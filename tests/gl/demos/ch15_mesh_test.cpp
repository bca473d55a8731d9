// Probes of mesh's STL variants (sec. 15.1): the shipped ASCII and binary STL files are one model in
// two formats, both variants show it (not the cow) and alike, and faceted: flat within each facet.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/MeshIO.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 300;
const Rgb kBackground{46, 51, 61};

bool IsMesh(Rgb p) { return Distance(p, kBackground) > 12; }

TEST(MeshStl, ShippedFilesAreOneModelInAsciiAndBinary) {
    std::string dir = std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/stl/", error;
    std::vector<vec3> asciiPoints, binaryPoints, asciiNormals, binaryNormals;
    ASSERT_TRUE(ReadSTL(dir + "Spider_ascii.stl", asciiPoints, asciiNormals, &error)) << error;
    ASSERT_TRUE(ReadSTL(dir + "Spider_binary.stl", binaryPoints, binaryNormals, &error)) << error;
    EXPECT_EQ(asciiPoints.size(), 3u * 1368);
    ASSERT_EQ(asciiPoints.size(), binaryPoints.size());
    for (size_t i = 0; i < asciiPoints.size(); i++)
        ASSERT_LT(length(asciiPoints[i] - binaryPoints[i]), 1e-4f) << "point " << i;
    std::string start(5, ' ');
    std::ifstream(dir + "Spider_ascii.stl").read(start.data(), 5);
    EXPECT_EQ(start, "solid");
    std::ifstream(dir + "Spider_binary.stl").read(start.data(), 5);
    EXPECT_NE(start, "solid");
}

// Of the pixels inside the mesh whose right neighbour is also inside, the fraction equal to it.
double EqualNeighbours(const Image &image, int *count) {
    int n = 0, equal = 0;
    for (int y = 0; y < kSize - 40; y++)  // below the text line
        for (int x = 1; x < kSize - 2; x++) {
            Rgb a = Pixel(image, x - 1, y), b = Pixel(image, x, y), c = Pixel(image, x + 1, y);
            if (!IsMesh(a) || !IsMesh(b) || !IsMesh(c)) continue;
            n++;
            equal += Distance(b, c) <= 1;
        }
    *count = n;
    return n ? double(equal) / n : 0;
}

PROBE_TEST("mesh", StlVariantsShowTheSpiderFaceted) {
    Image ascii = Render("mesh", "stl", kSize, kSize, 1),
          binary = Render("mesh", "stl-binary", kSize, kSize, 1), cow = Render("mesh", "", kSize, kSize, 1);
    ASSERT_FALSE(ascii.Empty() || binary.Empty() || cow.Empty());
    EXPECT_LT(MeanDifference(ascii, binary), .5) << "the two files hold the same model";
    EXPECT_GT(MeanDifference(ascii, cow), 5) << "the stl variants should show the spider, not the cow";
    int nStl = 0, nCow = 0;
    double stl = EqualNeighbours(ascii, &nStl), smooth = EqualNeighbours(cow, &nCow);
    std::printf("equal neighbours: stl %.2f of %d, smooth cow %.2f of %d\n", stl, nStl, smooth, nCow);
    EXPECT_GT(nStl, 3000) << "the spider is too small or missing";
    EXPECT_GT(stl, 2 * smooth) << "not flat within facets";
}

}  // namespace
}  // namespace abinitio::test
