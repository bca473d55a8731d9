// Probes of lights (exercise 11.5): the lights are dragged over the smooth face of exercise 10.2
// (a skin-coloured face, taller than wide, not a sphere), and with multisampling no pixel on the
// face's silhouette is lit brighter than both the face inside it and the background outside it (the
// lit varyings are centroid, so a pixel half off a triangle is not shaded from outside it).
#include <algorithm>
#include <string>

#include "../Harness.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
const Rgb kBackground{46, 51, 61};

bool IsBackground(Rgb p) { return Distance(p, kBackground) < 15; }
int Brightness(Rgb p) { return p.r + p.g + p.b; }

PROBE_TEST("lights", LightsLitObjectIsTheSmoothFace) {
    Image image = Render("lights", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize * 4 / 5; x++)  // left of the light's disk
            if (!IsBackground(Pixel(image, x, y)))
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    ASSERT_GT(x1 - x0, 80) << "nothing lit in the middle";
    EXPECT_GT(float(y1 - y0) / float(x1 - x0), 1.25f) << "not a face: as wide as it is tall";
    // the face of 10.2 in its skin colour, lit on the light's side (the right cheek)
    Rgb cheek = Pixel(image, (x0 + 3 * x1) / 4, (y0 + y1) / 2);
    EXPECT_GT(cheek.r, cheek.b + 40) << "not the skin colour";
    EXPECT_GT(cheek.g, cheek.b + 10) << "not the skin colour";
}

// Silhouette pixels (not background, beside a background pixel) brighter by more than 60 (channel
// sum) than both that background pixel and the pixel on the other side, inside the object.
int SilhouetteSpecks(const Image &image, int xMax) {
    int specks = 0;
    const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int y = 2; y < kSize - 2; y++)
        for (int x = 2; x < xMax; x++) {
            Rgb p = Pixel(image, x, y);
            if (IsBackground(p)) continue;
            for (const auto &d : steps) {
                Rgb out = Pixel(image, x + d[0], y + d[1]), in = Pixel(image, x - d[0], y - d[1]);
                if (IsBackground(out) && !IsBackground(in) &&
                    Brightness(p) > std::max(Brightness(in), Brightness(out)) + 60) {
                    specks++;
                    break;
                }
            }
        }
    return specks;
}

PROBE_TEST("lights", LightsSilhouetteHasNoLitSpecks) {
    for (const char *variant : {"", "colored"}) {
        Image image = Render("lights", variant, kSize, kSize, 1);
        ASSERT_FALSE(image.Empty());
        // left of the red disk (the coloured lights' disks are off the face, their rims are not specks)
        EXPECT_LE(SilhouetteSpecks(image, std::string(variant).empty() ? kSize * 4 / 5 : kSize), 2)
            << variant;
    }
}

}  // namespace
}  // namespace abinitio::test
