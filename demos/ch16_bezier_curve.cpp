// ch16_bezier_curve.cpp — Exercise: et Maintenant, Bézier! (book section 16.8, with secs 16.1-16.7)
// A 3-D cubic Bézier curve from four control points (red disks) that the mouse drags with the Mover
// (in the plane through the point perpendicular to the view), its control polygon dashed, the curve
// itself one LineStrip of 100 segments (sec 16.7), and, bonus 1, a dot moving from one end to the
// other and back over time: t = (1 - cos(pi time / 2)) / 2, one way in 2 s. Draws only through Draw.h.
// C2 at the joint (JoinC2, sec 16.6): the 3rd, 4th and 5th points collinear, the 4th midway, equal
// acceleration. The Frenet frame (sec 16.3): tangent orange, normal green, binormal purple; the
// curvature vector cyan (1/r, scaled by 0.3) with its osculating circle grey (sec 16.2).
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <vector>

#include "abinitio/Bezier.h"
#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Widgets.h"
#include "kit/BezierCurveScene.h"

using namespace abinitio;

namespace {

const vec3 background(.95f, .95f, .93f), polygonColor(.45f, .45f, .45f), pointColor(.85f, .1f, .1f),
    curveColor(.05f, .35f, .85f), dotColor(.1f, .1f, .1f), tangentColor(1, .55f, 0), normalColor(0, .65f, 0),
    binormalColor(.6f, 0, .8f), curvatureColor(0, .75f, .75f);

using namespace abinitio::kit::bezier_curve_scene;  // the curves, DotParameter, the camera's distance

// A line drawn as dashes of `dashes` pieces (every other one drawn).
void DashedLine(vec3 a, vec3 b, int dashes, vec3 color) {
    for (int i = 0; i < dashes; i += 2)
        Line(lerp(a, b, float(i) / dashes), lerp(a, b, float(i + 1) / dashes), 1.5f, color);
}

class BezierCurve : public Demo {
public:
    bool Init() override {
        Reset();
        return true;
    }
    void VariantChanged() override { Reset(); }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // Control polygon, curve, control points, then the dot (and frame) on top, depth test off.
    void Display(double time) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.fullview, Width(), Height());
        int n = NumCurves();
        for (int c = 0; c < n; c++)
            for (int i = 0; i < 3; i++) DashedLine(curves[c].p[i], curves[c].p[i + 1], 15, polygonColor);
        std::vector<vec3> points;
        for (int c = 0; c < n; c++) {
            curves[c].Polyline(100, points);
            LineStrip(points, curveColor, 1, 3);
        }
        for (int c = 0; c < n; c++)
            for (int i = 0; i < 4; i++) {
                vec3 *p = &curves[c].p[i];
                if (c == 1 && i == 0) continue;  // the joint is drawn (and picked) as curves[0].p[3]
                Disk(*p, 12, pointColor);
                if (mover.IsSet(p)) Disk(*p, 20, pointColor, 1, true);
            }
        // the dot: over both curves in turn for c2
        float u = DotParameter(time) * n;
        int c = std::min(int(u), n - 1);
        float t = u - c;
        vec3 dot = curves[c].Point(t);
        Disk(dot, 14, dotColor);
        if (VariantIs("frenet")) ShowFrame(curves[c], t);
    }
    // Press on a control point grabs it; anywhere else starts a camera drag.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (down) picked = Pick(x, y);
        vec3 *point = down && picked >= 0 ? PointAt(picked) : nullptr;
        MoverOrCameraButton(mover, camera, point, x, y, button, down, mods, Width(), Height());
    }
    // Drags the grabbed point (then restores C2 in the c2 variant) or the camera.
    void MouseMove(float x, float y, int mods) override {
        if (MoverOrCameraMove(mover, camera, x, y, mods, Width(), Height()) && NumCurves() == 2)
            JoinC2(curves[0], curves[1], picked);
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'R') Reset();
    }

private:
    Camera camera{1, 1, vec3(0, 0, 0), kCameraTranslation, 30};
    Mover mover;
    Bezier curves[2];
    int picked = -1;  // 0..6: curves[0].p[0..3], then curves[1].p[1..3] (JoinC2's numbering)

    int NumCurves() const { return VariantIs("c2") ? 2 : 1; }
    // The control point numbered i (see picked).
    vec3 *PointAt(int i) { return i <= 3 ? &curves[0].p[i] : &curves[1].p[i - 3]; }
    // The control point under the mouse (the nearest if several), or -1.
    int Pick(float x, float y) {
        int best = -1, count = NumCurves() == 2 ? 7 : 4;
        float bestD = 1e30f;
        for (int i = 0; i < count; i++) {
            vec3 p = *PointAt(i);
            float d = ScreenDSq(x, y, p, camera.fullview, Width(), Height());
            if (MouseOver(x, y, p, camera.fullview, Width(), Height()) && d < bestD) best = i, bestD = d;
        }
        return best;
    }
    // The initial curve(s) of this variant.
    void Reset() {
        mover.Unset();
        picked = -1;
        // frenet: turned, so the binormal (out of the curve's rough plane) reads in depth
        vec3 rotation = VariantIs("frenet") ? vec3(-20, 30, 0) : vec3(0, 0, 0);
        camera = Camera(std::max(1, Width()), std::max(1, Height()), rotation, kCameraTranslation, 30);
        if (NumCurves() == 1) {
            curves[0] = kSingle;
            return;
        }
        curves[0] = kFirstOfTwo;
        curves[1] = Bezier(kFirstOfTwo.p[3], vec3(0, 0, 0), vec3(0, 0, 0), kLastOfTwo);
        JoinC2(curves[0], curves[1], 2);  // sets curves[1].p[1] and p[2] from the first curve
    }
    // Frenet frame arrows, the curvature vector and the osculating circle at curve(t).
    void ShowFrame(const Bezier &curve, float t) {
        CurveFrame f = curve.Frenet(t);
        const float size = .5f;
        ArrowV(f.point, size * f.tangent, camera.modelview, camera.persp, tangentColor, 2.5f, 10);
        ArrowV(f.point, size * f.normal, camera.modelview, camera.persp, normalColor, 2.5f, 10);
        ArrowV(f.point, size * f.binormal, camera.modelview, camera.persp, binormalColor, 2.5f, 10);
        float k = length(curve.Curvature(t));
        if (k > 1e-3f) {
            ArrowV(f.point, .3f * curve.Curvature(t), camera.modelview, camera.persp, curvatureColor, 2, 10);
            float r = 1 / k;
            if (r < 4) {  // nearly straight: the circle would fill the screen
                vec3 centre = f.point + r * f.normal;
                std::vector<vec3> circle;
                for (int i = 0; i <= 72; i++) {
                    float a = 2 * 3.14159265f * i / 72;
                    circle.push_back(centre - r * (std::cos(a) * f.normal + std::sin(a) * f.tangent));
                }
                LineStrip(circle, polygonColor, .6f, 1);
            }
        }
        UseDrawShader(camera.fullview, Width(), Height());  // ArrowV restored it; be sure
    }
};

ABINITIO_DEMO(BezierCurve,
              {.id = "bezier-curve",
               .chapter = 16,
               .section = "16.8",
               .title = "et Maintenant, Bézier! A curve from four draggable control points",
               .keys = "drag a control point: move it (in the plane facing you); drag elsewhere: rotate; "
                       "shift-drag: move; wheel: dolly; R: reset the points",
               .variants = {{"c2", "bonus 2: two curves kept C2 at their joint while any point is dragged"},
                            {"frenet", "the Frenet frame and the curvature vector at the moving dot"}},
               .animates = true});

}  // namespace
