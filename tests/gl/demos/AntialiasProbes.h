// AntialiasProbes.h: what the probes of chapter 13's two-half demos (supersample, smooth-lines)
// share — the halves' geometry at the probes' size, the background, and the letter or cube region.
#pragma once
#include <string>
#include <vector>

#include "../Harness.h"

namespace abinitio::test::antialias {

constexpr int kSize = 400, kHalf = kSize / 2;
// The demos' background (kit/AntialiasHalves.h).
const Rgb kBackground{31, 33, 43};
// The letter and the cube lie in each half's upper part: below the label, above the magnifiers.
constexpr int kTop = kSize - 30, kBottom = int(.45f * kSize);

// Without the magnifiers (key M), whose outlines would cross the picture's edges.
inline std::string NoMagnifiers(const std::string &more = "") { return "0.05 key M" + more; }

// The letter (or cube) region of one half as pixels, to compare halves and renders.
inline std::vector<int> Region(const Image &image, int x0) {
    std::vector<int> v;
    for (int y = kBottom; y < kTop; y++)
        for (int x = x0; x < x0 + kHalf; x++) {
            Rgb p = Pixel(image, x, y);
            v.insert(v.end(), {p.r, p.g, p.b});
        }
    return v;
}

}  // namespace abinitio::test::antialias
