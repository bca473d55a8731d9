// Letter.h: what the probes of the colourful letter (ch04 letter, ch05 rotate-letter, ch06
// rotate-letter-3d) share: the letter placed in the window, and how many pixels differ from the
// picture the CPU reference (kit/Letter.h's ColorAt) predicts for it.
#pragma once
#include <vector>

#include "kit/Letter.h"
#include "probes/Geometry.h"

namespace abinitio::test::probes {

// The letter's corners in window pixels: its points SetUnitSize'd to unitSize, then the clip-space
// transform m, in a w x h window.
inline std::vector<vec2> PlacedLetter(float unitSize, const mat4 &m, int w, int h) {
    std::vector<vec2> p = kit::letter::UnitPoints(unitSize);
    for (vec2 &q : p) {
        vec4 c = m * vec4(q.x, q.y, 0, 1);
        q = ToPixels(vec2(c.x, c.y), w, h);
    }
    return p;
}

// Of the pixels farther than a margin from every letter's outline, how many were checked and how
// many differ (by more than a tolerance) from what the letters predict.
struct LetterCheck {
    int checked = 0, wrong = 0;
    // The fraction wrong (1 when nothing could be checked).
    double Fraction() const { return checked ? double(wrong) / checked : 1; }
};

// Compares the image with the letters at the given corners: the interpolated vertex colours inside
// (the first letter holding the pixel), the background outside.
inline LetterCheck CompareLetters(const Image &image, const std::vector<std::vector<vec2>> &letters,
                                  Rgb background, float margin = 1.5f, int tolerance = 12) {
    LetterCheck check;
    std::vector<int2> outline = kit::letter::OutlineEdges();
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            vec2 c(x + .5f, y + .5f);
            float d = 1e9f;
            for (const auto &pts : letters)
                for (int2 e : outline) d = std::min(d, SegmentDistance(c, pts[e.i1], pts[e.i2]));
            if (d < margin) continue;
            Rgb expect = background;
            vec3 color;
            for (const auto &pts : letters)
                if (kit::letter::ColorAt(pts, c, &color)) {
                    expect = ToRgb(color);
                    break;
                }
            check.checked++;
            check.wrong += Distance(Pixel(image, x, y), expect) > tolerance;
        }
    return check;
}

}  // namespace abinitio::test::probes
