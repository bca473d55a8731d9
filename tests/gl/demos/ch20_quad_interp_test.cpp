// Probes of quad-interp (sec 20.3): two triangles crease along the diagonal, the bilinear quad does
// not; the textured variant shows the texture.
// The book's figures (at 400 x 400, namespace figures): in the sphere variant (fig. 20-12) the two
// ways part at the pole, where one edge shrinks to a point, and nearly agree away from it; in the
// perspective variant (fig. 20-13) the corrected square's checker squares are where the 3-D square's
// project, the uncorrected one's are not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/QuadInterpScene.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 256;

double Luma(Rgb p) { return .3 * p.r + .59 * p.g + .11 * p.b; }

// Largest |second difference| of brightness along rows, over pixels of [x0, x1) whose neighbours
// (11 wide, 5 high) are all clearly quad, not background or its antialiased edge, and how many exceed 3.
std::pair<double, int> Kinks(const Image &image, int x0, int x1) {
    auto inQuad = [&](int x, int y) {
        for (int dy = -2; dy <= 2; dy++)
            for (int dx = -5; dx <= 5; dx++)
                if (Distance(Pixel(image, x + dx, y + dy), {46, 51, 61}) < 20) return false;
        return true;
    };
    double worst = 0;
    int n = 0;
    for (int y = 3; y < image.height - 3; y++)
        for (int x = std::max(x0, 6); x < std::min(x1, image.width - 6); x++) {
            if (!inQuad(x, y)) continue;
            // across two pixels, so the 8-bit rounding of a smooth gradient stays small
            double s = std::fabs(Luma(Pixel(image, x - 2, y)) - 2 * Luma(Pixel(image, x, y)) +
                                 Luma(Pixel(image, x + 2, y)));
            worst = std::max(worst, s);
            n += s > 3;
        }
    return {worst, n};
}

PROBE_TEST("quad-interp", TwoTrianglesCreaseAlongTheDiagonalBilinearDoesNot) {
    Image image = Render("quad-interp", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    auto [splitWorst, splitKinks] = Kinks(image, 0, kSize / 2);
    auto [bilinearWorst, bilinearKinks] = Kinks(image, kSize / 2, kSize);
    printf("quad-interp: split worst %.1f kinks %d; bilinear worst %.1f kinks %d\n", splitWorst, splitKinks,
           bilinearWorst, bilinearKinks);
    EXPECT_GT(splitKinks, 40) << "no crease along the two-triangle diagonal";
    EXPECT_LT(bilinearKinks, splitKinks / 8) << "the bilinear quad has a crease too";
    EXPECT_GT(splitWorst, 2 * bilinearWorst);
    // Both halves are the same quad: similar brightness overall.
    Image textured = Render("quad-interp", "textured", kSize, kSize, 1);
    ASSERT_FALSE(textured.Empty());
    EXPECT_GT(MeanDifference(image, textured), 5) << "the textured variant shows no texture";
}

// The figures' probes, at their own size.
namespace figures {

constexpr int kSize = 400;
const Camera kCamera = kit::quad_interp_scene::StartCamera(kSize, kSize);  // the demo's camera
const mat4 kPersp = kCamera.persp, kView = kCamera.modelview;

// The two kinds of checker square: white (lit) and blue.
bool IsBlue(Rgb p) { return p.b > p.r + 40; }
bool IsWhite(Rgb p) { return p.b < p.r + 25 && p.r > 60; }

// Counts samples whose colour disagrees with the checker's parity (and samples that are neither
// colour); the first clear sample fixes which parity is blue.
struct Checker {
    int blueParity = -1, wrong = 0, samples = 0;
    void Sample(Rgb p, int parity) {
        samples++;
        if (!IsBlue(p) && !IsWhite(p)) return void(wrong++);
        int blueIs = IsBlue(p) ? parity : 1 - parity;
        if (blueParity < 0) blueParity = blueIs;
        wrong += blueIs != blueParity;
    }
};
vec2 Screen(const mat4 &model, vec3 p) {
    return ScreenPoint(Vec3(model * vec4(p, 1)), kPersp * kView, kSize, kSize);
}
Rgb At(const Image &image, vec2 q) { return Pixel(image, int(q.x + .5f), int(q.y + .5f)); }

PROBE_TEST("quad-interp", QuadInterpPerspectiveCorrectionPutsTheSquaresWhereTheyProject) {
    Image image = Render("quad-interp", "perspective", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    Checker sides[2];
    for (int side = 0; side < 2; side++) {
        mat4 model = Translate(.5f * (side ? .95f : -.95f), .1f, 3) * RotateX(-72) * Scale(.32f, 1.2f, 1);
        // the centres of the 8 x 8 squares, and points a quarter of the way across each
        for (int a = 0; a < 8; a++)
            for (int b = 0; b < 8; b++)
                for (vec2 f : {vec2(.5f, .5f), vec2(.25f, .25f), vec2(.75f, .75f)}) {
                    vec2 uv((a + f.x) / 8, (b + f.y) / 8);
                    sides[side].Sample(At(image, Screen(model, vec3(2 * uv.x - 1, 2 * uv.y - 1, 0))),
                                       (a + b) % 2);
                }
    }
    printf("quad-interp perspective: %d samples, wrong left %d right %d\n", sides[1].samples, sides[0].wrong,
           sides[1].wrong);
    EXPECT_LE(sides[1].wrong, 3) << "the perspective-corrected square's checker is not where it projects";
    EXPECT_GE(sides[0].wrong, 20) << "without the correction the checker should land elsewhere";
}

// Where a point of the unit sphere shows on one side (0 left, 1 right) of the sphere variant.
vec2 OnSphere(int side, vec3 n) {
    return Screen(Translate(side ? .95f : -.95f, 0, 0) * RotateX(50) * Scale(.85f), n);
}
// Mean channel difference between the left and right spheres over a disc of radius r about n.
double SidesDiffer(const Image &image, vec3 n, int r) {
    vec2 left = OnSphere(0, n), right = OnSphere(1, n);
    double sum = 0;
    int count = 0;
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++)
            if (dx * dx + dy * dy <= r * r) {
                vec2 d = vec2(float(dx), float(dy));
                sum += Distance(At(image, left + d), At(image, right + d)) / 3.;
                count++;
            }
    return sum / count;
}

PROBE_TEST("quad-interp", QuadInterpSphereTrianglesAndBilinearPartAtThePole) {
    Image image = Render("quad-interp", "sphere", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // at the pole a quad's edge is a point: the two-triangle sphere loses the degenerate triangle's
    // texture there (a solid cap), the bilinear one keeps its squares; away from it they nearly agree
    double pole = SidesDiffer(image, vec3(0, 1, 0), 8);
    double away = SidesDiffer(image, vec3(0, .5f, std::sqrt(.75f)), 8);
    printf("quad-interp sphere: sides differ %.1f at the pole, %.1f at 60 degrees from it\n", pole, away);
    EXPECT_GT(pole, 35) << "the pole looks the same both ways";
    EXPECT_GT(pole, 2.5 * away) << "the two ways differ as much away from the pole";
}

}  // namespace figures

}  // namespace
}  // namespace abinitio::test
