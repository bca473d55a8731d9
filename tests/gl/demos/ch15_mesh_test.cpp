// Probes of mesh (secs 15.1-15.5): a cow of plausible size, faceted shading piecewise constant, the
// texture's colours, background through the culled cut, and the Euler/genus text in the corner.
//
// Probes of mesh's STL variants (sec. 15.1): the shipped ASCII and binary STL files are one model in
// two formats, both variants show it (not the cow) and alike, and faceted: flat within each facet.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/MeshIO.h"
#include "kit/MeshScene.h"
#include "probes/Geometry.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
const Rgb kBackground = probes::ToRgb(kit::mesh_scene::kBackground);  // (46, 51, 61)

bool IsBackground(Rgb p) { return Distance(p, kBackground) <= 3; }

// Pixels of the mesh: not background, below the text band at the top.
std::vector<Rgb> MeshPixels(const Image &image) {
    std::vector<Rgb> pixels;
    for (int y = 0; y < kSize - 45; y++)
        for (int x = 0; x < kSize; x++)
            if (!IsBackground(Pixel(image, x, y))) pixels.push_back(Pixel(image, x, y));
    return pixels;
}

PROBE_TEST("mesh", CowCoversAPlausibleRegionInItsColour) {
    Image image = Render("mesh", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<Rgb> pixels = MeshPixels(image);
    double fraction = double(pixels.size()) / (kSize * kSize);
    EXPECT_GT(fraction, .15) << "the cow is too small or missing";
    EXPECT_LT(fraction, .6) << "the cow fills too much of the window";
    int blue = 0;
    for (Rgb p : pixels) blue += p.b > p.r + 20;
    EXPECT_GT(blue, int(pixels.size()) * 9 / 10) << "the untextured cow is not in its blue";
    // the corners are background: the cow is framed, not cut off
    EXPECT_TRUE(IsBackground(Pixel(image, 2, 2)) && IsBackground(Pixel(image, kSize - 3, 2)));
}

// Statistics along rows inside the mesh (every pixel of a 3x5 neighbourhood is mesh): how often two
// neighbours are equal, and how often the shade kinks (second difference, channels summed, >= 8).
// Smooth shading changes gradually: few equal neighbours, few kinks; faceted shading is flat within a
// facet and steps between facets: many of both.
struct RowStats {
    double flat = 0, kinks = 0;
};
RowStats Rows(const Image &image) {
    auto inside = [&](int x, int y) {
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -2; dx <= 2; dx++)
                if (IsBackground(Pixel(image, x + dx, y + dy))) return false;
        return true;
    };
    int n = 0, flat = 0, kinks = 0;
    for (int y = 1; y < kSize - 45; y++)
        for (int x = 2; x < kSize - 2; x++) {
            if (!inside(x, y)) continue;
            Rgb a = Pixel(image, x - 1, y), b = Pixel(image, x, y), c = Pixel(image, x + 1, y);
            int second =
                std::abs(a.r - 2 * b.r + c.r) + std::abs(a.g - 2 * b.g + c.g) + std::abs(a.b - 2 * b.b + c.b);
            n++;
            flat += Distance(b, c) == 0;
            kinks += second >= 8;
        }
    return {double(flat) / std::max(n, 1), double(kinks) / std::max(n, 1)};
}

PROBE_TEST("mesh", FacetedShadingIsPiecewiseConstant) {
    Image smooth = Render("mesh", "", kSize, kSize, 1), faceted = Render("mesh", "faceted", kSize, kSize, 1);
    ASSERT_FALSE(smooth.Empty() || faceted.Empty());
    EXPECT_GT(MeanDifference(smooth, faceted), 1) << "faceted looks like smooth";
    RowStats s = Rows(smooth), f = Rows(faceted);
    // (measured: equal neighbours 0.47 faceted vs 0.10 smooth; kinks 0.35 vs 0.09)
    EXPECT_GT(f.flat, 2.5 * s.flat) << "not flat within facets: faceted " << f.flat << " vs smooth "
                                    << s.flat;
    EXPECT_GT(f.kinks, 2.5 * s.kinks)
        << "no steps between facets: faceted " << f.kinks << " vs smooth " << s.kinks;
}

PROBE_TEST("mesh", TexturedCowCarriesTheTexturesColours) {
    Image image = Render("mesh", "textured", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    std::vector<Rgb> pixels = MeshPixels(image);
    ASSERT_GT(pixels.size(), 10000u);
    int warm = 0, darkSpots = 0;
    for (Rgb p : pixels) {
        warm += p.r > p.b + 12 && p.r >= p.g;                                     // the pale pink hide
        darkSpots += std::max({p.r, p.g, p.b}) < 90 && std::abs(p.r - p.b) <= 6;  // the grey patches
    }
    EXPECT_GT(warm, int(pixels.size()) / 3) << "the texture's pink is missing";
    EXPECT_GT(darkSpots, int(pixels.size()) / 30) << "the texture's dark patches are missing";
}

PROBE_TEST("mesh", CullingShowsTheBackgroundThroughTheCut) {
    Image culled = Render("mesh", "culled", kSize, kSize, 1);
    Image inside = Render("mesh", "culled", kSize, kSize, 1, "0.1 key C");  // culling off
    ASSERT_FALSE(culled.Empty() || inside.Empty());
    int opened = 0, closed = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            bool bgCulled = IsBackground(Pixel(culled, x, y)), bgInside = IsBackground(Pixel(inside, x, y));
            opened += bgCulled && !bgInside;
            closed += !bgCulled && bgInside;
        }
    EXPECT_GT(opened, kSize * kSize / 20) << "culling did not remove the inside seen through the cut";
    EXPECT_EQ(closed, 0) << "culling added pixels";
}

PROBE_TEST("mesh", EulerCharacteristicAndGenusAreWrittenInTheCorner) {
    for (const char *variant : {"", "culled"}) {
        Image image = Render("mesh", variant, kSize, kSize, 1);
        ASSERT_FALSE(image.Empty());
        int white = 0;
        for (int y = kSize - 40; y < kSize - 5; y++)
            for (int x = 5; x < 120; x++) white += Near(Pixel(image, x, y), 255, 255, 255, 40);
        EXPECT_GT(white, 60) << "no text in the upper left corner (variant '" << variant << "')";
    }
}

}  // namespace
}  // namespace abinitio::test

// Probes of mesh's STL variants (sec. 15.1): the shipped ASCII and binary STL files are one model in
// two formats, both variants show it (not the cow) and alike, and faceted: flat within each facet.
namespace abinitio::test::stl {
namespace {

constexpr int kSize = 300;
const Rgb kBackground = probes::ToRgb(kit::mesh_scene::kBackground);  // (46, 51, 61)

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
}  // namespace abinitio::test::stl
