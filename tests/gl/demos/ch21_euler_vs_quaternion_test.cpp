// Probes of euler-vs-quaternion (sec. 21.4, figs. 21-1 and 21-10): four panels fill the window, Euler
// above and quaternion below, oblique left and side right; the frames are axis triads (red, green,
// blue lines from the origin, where the projected axes are); in the side view the quaternion's
// sweeps of the axis tips are one straight line while the Euler sweeps bow up and down off it.
#include <algorithm>
#include <cmath>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/Quaternion.h"
#include "kit/EulerVsQuaternionScene.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400, kPanel = kSize / 2;
// The demo's views and Euler interpolation (kit/EulerVsQuaternionScene.h) and perspective.
using namespace kit::euler_vs_quaternion_scene;
const mat4 kPersp = kit::ViewPerspective(1);

// Where p shows in the panel at (column, row), row 0 the top (Euler), column 0 the oblique view.
vec2 InPanel(vec3 p, int column, int row) {
    vec2 q = ScreenPoint(p, kPersp * (column == 0 ? kOblique : kSide), kPanel, kPanel);
    return q + vec2(float(column * kPanel), float((1 - row) * kPanel));
}
// The sweeps' pastel colours (an axis colour lightened) as against the axes' pure ones.
bool IsSweep(Rgb p) {
    int hi = std::max({p.r, p.g, p.b}), lo = std::min({p.r, p.g, p.b});
    return hi > 200 && lo > 62 && lo < 105;
}

// True if p is pure-ish axis colour i (0 red, 1 green, 2 blue).
bool IsAxis(Rgb p, int i) {
    int c[3] = {p.r, p.g, p.b};
    return c[i] > 180 && c[(i + 1) % 3] < 110 && c[(i + 2) % 3] < 110;
}

PROBE_TEST("euler-vs-quaternion", EulerVsQuaternionFramesAreAxisTriads) {
    Image image = Render("euler-vs-quaternion", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // the second key turns X to y, Y to z, Z to x: its axis i lies along the first key's axis i + 1
    const vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int row = 0; row < 2; row++)
        for (int column = 0; column < 2; column++)
            for (int i = 0; i < 3; i++) {
                int narrow = 0, wide = 0;  // beyond the half-size frames in between
                for (float f : {.65f, .75f, .85f}) {
                    vec2 a = InPanel(vec3(), column, row), q = InPanel(f * axes[(i + 1) % 3], column, row);
                    narrow += IsAxis(Pixel(image, int(q.x + .5f), int(q.y + .5f)), i);
                    // the first key's wide line shows its colour either side of the second's narrow one
                    vec2 c = InPanel(f * axes[i], column, row),
                         side = normalize(vec2(a.y - c.y, c.x - a.x)) * 2.5f;
                    wide += IsAxis(Pixel(image, int(c.x + side.x + .5f), int(c.y + side.y + .5f)), i) ||
                            IsAxis(Pixel(image, int(c.x - side.x + .5f), int(c.y - side.y + .5f)), i);
                }
                EXPECT_GE(narrow, 2) << "no second-key axis " << i << " in panel " << column << ", " << row;
                EXPECT_GE(wide, 2) << "no first-key axis " << i << " in panel " << column << ", " << row;
            }
}

PROBE_TEST("euler-vs-quaternion", EulerVsQuaternionSideViewShowsThePlanarSweepAgainstTheWobble) {
    Image image = Render("euler-vs-quaternion", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    // the rows the sweeps cover in each side-view panel
    for (int row = 0; row < 2; row++) {
        int y0 = kSize, y1 = -1, count = 0;
        for (int y = (1 - row) * kPanel; y < (2 - row) * kPanel; y++)
            for (int x = kPanel; x < kSize; x++)
                if (IsSweep(Pixel(image, x, y))) count++, y0 = std::min(y0, y), y1 = std::max(y1, y);
        ASSERT_GT(count, 60) << "no sweeps in the side view, row " << row;
        if (row == 1) {
            EXPECT_LE(y1 - y0, 7) << "the quaternion's sweeps are not one straight line";
            // at the height where the axis tips' circle lies
            EXPECT_NEAR((y0 + y1) / 2.f, InPanel(vec3(1, 0, 0), 1, 1).y, 3);
        } else
            EXPECT_GT(y1 - y0, 30) << "the Euler sweeps should bow off the plane";
    }
}

PROBE_TEST("euler-vs-quaternion", EulerVsQuaternionPanelsFillTheWindow) {
    Image image = Render("euler-vs-quaternion", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    Rgb background = Pixel(image, kPanel / 2, kPanel - 3);
    for (int row = 0; row < 2; row++)
        for (int column = 0; column < 2; column++) {
            int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;
            // below the panel's label and above the status line
            for (int y = (1 - row) * kPanel + 25; y < (2 - row) * kPanel - 25; y++)
                for (int x = column * kPanel + 2; x < (column + 1) * kPanel - 2; x++)
                    if (Distance(Pixel(image, x, y), background) > 60)
                        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                        y1 = std::max(y1, y);
            EXPECT_GT(x1 - x0, .5 * kPanel) << "panel " << column << ", " << row << " is mostly empty";
            EXPECT_GT(y1 - y0, .3 * kPanel) << "panel " << column << ", " << row << " is mostly empty";
        }
}

PROBE_TEST("euler-vs-quaternion", EulerVsQuaternionTipsRideTheTwoInterpolations) {
    // time 1 is the middle (t = .5); times 0 and 2 the keys, where both agree
    Quaternion qb(EulerAt(1));
    for (double time : {0.0, 1.0, 2.0}) {
        float t = time == 0 ? 0.f : time == 1 ? .5f : 1.f;
        Image image = Render("euler-vs-quaternion", "", kSize, kSize, time);
        ASSERT_FALSE(image.Empty());
        mat4 frames[2] = {EulerAt(t), Slerp(Quaternion(), qb, t).GetMatrix()};
        for (int row = 0; row < 2; row++)
            for (int column = 0; column < 2; column++)
                for (vec3 axis : {vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)}) {
                    vec2 q = InPanel(Vec3(frames[row] * vec4(axis, 0)), column, row);
                    Rgb p = Pixel(image, int(q.x + .5f), int(q.y + .5f));
                    EXPECT_GT(std::min({p.r, p.g, p.b}), 220) << "no white dot at time " << time;
                }
    }
    // in the middle the Euler tips are far from where the slerp puts them
    vec3 x = Vec3(Slerp(Quaternion(), qb, .5f).GetMatrix() * vec4(1, 0, 0, 0));
    EXPECT_GT(length(InPanel(x, 0, 0) - InPanel(Vec3(EulerAt(.5f) * vec4(1, 0, 0, 0)), 0, 0)), 15);
}

}  // namespace
}  // namespace abinitio::test
