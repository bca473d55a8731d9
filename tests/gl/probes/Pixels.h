// Pixels.h: the pixel measures several demos' probes share — counting the pixels that pass a test,
// the blob of such pixels (count, centroid, bounding box) in a rectangle, brightness and pure colours.
#pragma once
#include <algorithm>
#include <cstdlib>

#include "Harness.h"

namespace abinitio::test::probes {

// How many pixels of the image pass the test.
template <typename F>
int CountPixels(const Image &image, F test) {
    int n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) n += test(Pixel(image, x, y));
    return n;
}

// The pixels that pass a test: how many, their centroid (of the pixels' lower-left corners) and
// their bounding box (inclusive).
struct Blob {
    int count = 0;
    vec2 centre;
    int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
};

// The blob of the pixels (x, y) for which where(x, y) holds that pass the test.
template <typename F, typename W>
Blob FindBlobWhere(const Image &image, F test, W where) {
    Blob b;
    double sx = 0, sy = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            if (where(x, y) && test(Pixel(image, x, y))) {
                b.count++, sx += x, sy += y;
                b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
                b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
            }
    if (b.count) b.centre = vec2(float(sx / b.count), float(sy / b.count));
    return b;
}

// The blob of pixels that pass the test in the rectangle [x0, x1) x [y0, y1) (x1, y1 < 0: the image's).
template <typename F>
Blob FindBlob(const Image &image, F test, int x0 = 0, int x1 = -1, int y0 = 0, int y1 = -1) {
    return FindBlobWhere(image, test, [&](int x, int y) {
        return x >= x0 && y >= y0 && (x1 < 0 || x < x1) && (y1 < 0 || y < y1);
    });
}

// The blob is a dot (more than 40 pixels) centred within 1.5 pixels of want.
inline void ExpectBlobAt(const Blob &b, vec2 want, const char *what) {
    EXPECT_GT(b.count, 40) << what << " dot missing";
    EXPECT_NEAR(b.centre.x, want.x, 1.5) << what;
    EXPECT_NEAR(b.centre.y, want.y, 1.5) << what;
}

// Chebyshev distance (up to limit) from (x, y) to the nearest pixel that passes the test; limit + 1
// if none does.
template <class F>
int DistanceTo(const Image &image, int x, int y, int limit, F test) {
    for (int d = 0; d <= limit; d++)
        for (int dy = -d; dy <= d; dy++)
            for (int dx = -d; dx <= d; dx++) {
                if (std::max(std::abs(dx), std::abs(dy)) != d) continue;
                int u = x + dx, v = y + dy;
                if (u >= 0 && v >= 0 && u < image.width && v < image.height && test(Pixel(image, u, v)))
                    return d;
            }
    return limit + 1;
}

// Brightness of a pixel, 0..255.
inline float Luminance(Rgb p) { return .299f * p.r + .587f * p.g + .114f * p.b; }

// Saturated red, green and blue (the demos' dots and disks).
inline bool IsRed(Rgb p) { return p.r > 200 && p.g < 60 && p.b < 60; }
inline bool IsGreen(Rgb p) { return p.g > 200 && p.r < 60 && p.b < 60; }
inline bool IsBlue(Rgb p) { return p.b > 200 && p.r < 60 && p.g < 60; }

}  // namespace abinitio::test::probes
