// Probes of numbers (sec 12.7): red label pixels lie just beside the projected vertices, every vertex
// has its label, and none lie elsewhere — for the cube's corners and the face's vertices.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Embedded.h"
#include "abinitio/MeshBasics.h"
#include "kit/Cube.h"
#include "kit/NumbersScene.h"

namespace abinitio::test {
using namespace abinitio::kit;
namespace {

constexpr int kSize = 400;

// Red label pixels of an image.
bool IsLabel(Rgb p) { return p.r > 150 && p.r - p.g > 60 && p.r - p.b > 60; }

// Each red pixel's distance in boxes from a label anchor: a label starts at its point's projection
// (the left end of its baseline) and runs right for up to 2 digits at 12 pixels, up to about one em.
struct LabelCheck {
    int labelPixels = 0, stray = 0, pointsLabelled = 0, points = 0;
};

LabelCheck CheckLabels(const Image &image, const std::vector<vec3> &points, const mat4 &view) {
    LabelCheck c;
    std::vector<vec2> anchors;
    for (vec3 p : points) anchors.push_back(ScreenPoint(p, view, image.width, image.height));
    std::vector<int> perPoint(points.size(), 0);
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            if (!IsLabel(Pixel(image, x, y))) continue;
            c.labelPixels++;
            bool near = false;
            for (size_t i = 0; i < anchors.size(); i++) {
                float ox = x + .5f - anchors[i].x, oy = y + .5f - anchors[i].y;
                if (ox > -2 && ox < 18 && oy > -4 && oy < 13) {
                    near = true;
                    perPoint[i]++;
                }
            }
            c.stray += !near;
        }
    c.points = int(points.size());
    for (int n : perPoint) c.pointsLabelled += n >= 4;
    return c;
}

PROBE_TEST("numbers", NumbersBesideEveryCubeCorner) {
    Image image = Render("numbers", "cube", kSize, kSize);
    ASSERT_FALSE(image.Empty());
    std::vector<vec3> points(std::begin(cube::points), std::end(cube::points));
    LabelCheck c = CheckLabels(image, points, kit::numbers_scene::CubeCamera(kSize, kSize).fullview);
    std::printf("cube: %d label pixels, %d stray, %d of %d corners labelled\n", c.labelPixels, c.stray,
                c.pointsLabelled, c.points);
    EXPECT_GT(c.labelPixels, 8 * 10);
    EXPECT_EQ(c.stray, 0) << "red pixels far from every vertex";
    EXPECT_EQ(c.pointsLabelled, 8);
    // The same check finds misplaced labels: against the unrotated view most are stray.
    LabelCheck wrong =
        CheckLabels(image, points, Camera(kSize, kSize, vec3(0, 0, 0), vec3(0, 0, -8), 30).fullview);
    EXPECT_GT(wrong.stray, c.labelPixels / 2);
}

PROBE_TEST("numbers", NumbersBesideEveryFaceVertex) {
    Image image = Render("numbers", "", kSize, kSize);
    ASSERT_FALSE(image.Empty());
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::vector<int2> creases;
    const char *text = EmbeddedText("face.txt");
    ASSERT_TRUE(text && ReadFaceData(text, points, triangles, creases));
    SetUnitSize(points);
    LabelCheck c = CheckLabels(image, points, kit::numbers_scene::FaceCamera(kSize, kSize).fullview);
    std::printf("face: %d label pixels, %d stray, %d of %d vertices labelled\n", c.labelPixels, c.stray,
                c.pointsLabelled, c.points);
    EXPECT_GT(c.labelPixels, c.points * 10);
    EXPECT_EQ(c.stray, 0) << "red pixels far from every vertex";
    EXPECT_GT(c.pointsLabelled, c.points * 95 / 100);
}

}  // namespace
}  // namespace abinitio::test
