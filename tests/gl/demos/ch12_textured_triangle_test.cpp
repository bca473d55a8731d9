// Probes of textured-triangle's bump variant (exercise 14.5): texture and bump map together on the
// textured triangle of 12.4 — the bump map changes the shading where the depth map (the Earth's
// elevation) has relief and not where it is flat (the oceans), and the paired texture shows through
// (blue oceans, where the depth map is 0).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
// The demo's triangle, uvs and view (demos/ch12_textured_triangle.cpp).
const vec3 kPoints[] = {{-.4f, -.5f, 0}, {-.1f, .8f, 0}, {.6f, -.5f, 0}};
const vec2 kUvs[] = {{0, 0}, {0, 1}, {1, 1}};

// The largest height step (0..255) between neighbours within r texels of uv in the depth map.
int Relief(const Image &depth, vec2 uv, int r) {
    int cx = int(uv.x * depth.width), cy = int(uv.y * depth.height), most = 0;
    auto h = [&](int x, int y) {
        return int(depth.At(std::clamp(x, 0, depth.width - 1), std::clamp(y, 0, depth.height - 1))[0]);
    };
    for (int y = cy - r; y <= cy + r; y++)
        for (int x = cx - r; x <= cx + r; x++)
            most = std::max({most, std::abs(h(x + 1, y) - h(x, y)), std::abs(h(x, y + 1) - h(x, y))});
    return most;
}

PROBE_TEST("textured-triangle", BumpVariantShadesTheDepthMapsRelief) {
    Image depth;
    std::string error;
    ASSERT_TRUE(
        ReadImage(std::string(ABINITIO_SOURCE_DIR) + "/assets/textures/earth/srtm_ramp2.world.5400x2700.jpg",
                  depth, &error))
        << error;
    Image bumped = Render("textured-triangle", "bump", kSize, kSize, .3),
          unbumped = Render("textured-triangle", "bump", kSize, kSize, .3, "0.1 key N");
    ASSERT_FALSE(bumped.Empty() || unbumped.Empty());
    Camera camera(kSize, kSize, vec3(0, 0, 0), vec3(-.1f, -.15f, -3), 30);
    vec2 s[3];
    for (int k = 0; k < 3; k++) s[k] = ScreenPoint(kPoints[k], camera.fullview, kSize, kSize);
    auto edge = [](vec2 p, vec2 q, vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    float area = edge(s[0], s[1], s[2]);
    double reliefDiff = 0, flatDiff = 0;
    int nRelief = 0, nFlat = 0, blueFlat = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            vec2 q(x + .5f, y + .5f);
            // barycentric weights (the triangle faces the eye head on, so they are the object's)
            float w0 = edge(s[1], s[2], q) / area, w1 = edge(s[2], s[0], q) / area, w2 = 1 - w0 - w1;
            if (std::min({w0, w1, w2}) < .02f) continue;
            vec2 uv = w0 * kUvs[0] + w1 * kUvs[1] + w2 * kUvs[2];
            int relief = Relief(depth, uv, 2), d = Distance(Pixel(bumped, x, y), Pixel(unbumped, x, y));
            if (relief >= 12) reliefDiff += d, nRelief++;
            if (relief <= 1) {
                flatDiff += d, nFlat++;
                Rgb c = Pixel(bumped, x, y);
                blueFlat += c.b > c.r + 10;
            }
        }
    reliefDiff /= std::max(nRelief, 1), flatDiff /= std::max(nFlat, 1);
    std::printf("bump triangle: %d relief pixels differ by %.1f, %d flat ones by %.1f (%d blue)\n", nRelief,
                reliefDiff, nFlat, flatDiff, blueFlat);
    EXPECT_GT(nRelief, 500);
    EXPECT_GT(nFlat, 5000);
    EXPECT_GT(reliefDiff, 15) << "the bump map does not show the depth map's relief";
    EXPECT_LT(flatDiff, 3) << "the shading changed where the depth map is flat";
    EXPECT_GT(blueFlat, nFlat * 8 / 10) << "the Earth's texture (blue oceans) does not show";
}

}  // namespace
}  // namespace abinitio::test
