// ch17_text.cpp — Text (book sections 17.2-17.4 and the exercise, with sec 16.3's frame)
// Default: lines of text at pixel positions in several sizes of both shipped fonts (Open Sans and the
// monospace Hack, sec 17.2 and exercise part 1), and a rotating wire cube whose corners are labelled
// by text anchored at their 3-D points (the second routine of sec 17.3).
// The spiral (sec 17.3, figure 17-2) warps every glyph corner, changing position, scale and
// orientation. Along the curve (exercise part 2) each character is drawn under fullview * frame(t) at
// equal arc-length steps, the frame's up-axis kept on the viewer's side of the curve's plane
// (UprightFrame); the book's v, n, b frame (normal toward the centre of curvature) instead flips the
// characters past the inflection, which is what the bonus asks about.
// Differs from the book: along the curve the up-axis stays on the viewer's side (UprightFrame), not v, n, b.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "abinitio/Bezier.h"
#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Text.h"
#include "abinitio/Widgets.h"
#include "kit/TextScene.h"

using namespace abinitio;

namespace {

const vec3 background(.96f, .95f, .9f), ink(.1f, .1f, .3f), cubeColor(.5f, .5f, .55f),
    labelColor(.75f, .1f, .1f), curveColor(.6f, .6f, .6f), pointColor(.85f, .1f, .1f);

// The lines of the default variant, the cube, the curve and the view: kit/TextScene.h. Lines of
// different sizes are spaced by their fonts' metrics: from one baseline to the next is the upper
// line's descent plus the lower line's ascent and its font's line gap (its line height less ascent
// and descent), so a small line under a big one clears the big one's descenders and never crowds it.
using namespace abinitio::kit::text_scene;

// The curve variants' text.
const char *curveText = "Text follows a Bézier curve!";
constexpr float curveTextSize = 22;

// The book's spiral (sec 17.3), scaled to a 400-pixel window: a point alpha radians round.
vec2 Spiral(float x, float scale) {
    float alpha = x / 50, mag = .7f * scale * alpha * alpha;
    return mag * vec2(std::cos(alpha), -std::sin(alpha));  // clockwise: glyph tops face outward
}
const char *spiralText = "Around and around the text goes, growing as it spirals";

class TextSizes : public Demo {
public:
    bool Init() override {
        std::string error;
        for (int i = 0; i < int(std::size(kLines)); i++) {
            const TextLine &l = kLines[i];
            if (!fonts[i].Load(l.mono ? MonospaceFontFile() : DefaultFontFile(), int(l.size), &error))
                status = error;  // the default font stands in
        }
        Reset();
        return true;
    }
    void VariantChanged() override { Reset(); }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // The default variant turns its cube with time; the spiral and curve variants hold still.
    bool OnCurve() const { return VariantIs("curve") || VariantIs("curve-frenet"); }
    bool Animating() const override { return !VariantIs("spiral") && !OnCurve(); }
    void Display(double time) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        if (VariantIs("spiral"))
            DisplaySpiral();
        else if (OnCurve())
            DisplayCurve();
        else
            DisplayLinesAndCube(time);
    }
    // Press on a control point grabs it (curve variants); anywhere else rotates the camera.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (!down) {
            mover.Up();
            camera.MouseUp();
            return;
        }
        for (vec3 &p : curve.p)
            if (OnCurve() && MouseOver(x, y, p, camera.fullview, Width(), Height())) {
                mover.Down(&p, x, y, camera.modelview, camera.persp, Width(), Height());
                return;
            }
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override {
        MoverOrCameraMove(mover, camera, x, y, mods, Width(), Height());
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'R') Reset();
    }

private:
    Camera camera = StartCamera();
    Mover mover;
    Bezier curve = kCurve;
    Font fonts[std::size(kLines)];

    // Text sizes are pixels in a 400-pixel window, scaled with the window (within reason) so that the
    // layout holds in small previews and on high-density screens.
    float TextScale() const { return std::clamp(std::min(Width(), Height()) / 400.f, .6f, 3.f); }
    // The initial curve and view.
    void Reset() {
        mover.Unset();
        curve = kCurve;
        camera = StartCamera(Width(), Height());
    }

    // Pixel-positioned lines at the upper left; a turning cube with labelled corners at the lower right.
    void DisplayLinesAndCube(double time) {
        float y = float(Height()) - kLineTop, scale = TextScale(), descent = 0;
        for (int i = 0; i < int(std::size(kLines)); i++) {
            const Font &font = fonts[i];
            float size = scale * kLines[i].size;
            float gap = font.LineHeight(size) - font.Ascender(size) + font.Descender(size);
            y -= descent + std::max(0.f, gap) + font.Ascender(size);
            fonts[i].Draw(kLines[i].text, kLineLeft, y, Width(), Height(), ink, size);
            descent = -font.Descender(size);
        }
        mat4 model = CubeModel(time);  // centred at (.7, -.7, 0), half-size .45, turning about y
        mat4 fullview = camera.fullview * model;
        UseDrawShader(fullview, Width(), Height());
        vec3 corners[8];
        for (int i = 0; i < 8; i++) corners[i] = vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
        for (int i = 0; i < 8; i++)
            for (int bit : {1, 2, 4})
                if (!(i & bit)) Line(corners[i], corners[i | bit], 2, cubeColor);
        for (int i = 0; i < 8; i++) {
            Disk(corners[i], 7, labelColor);
            RenderText(corners[i], fullview, labelColor, 16, "%c", 'A' + i);
        }
    }

    // Sec 17.3: each glyph corner (x along the baseline, y up) goes to the spiral about the centre,
    // the top of the text 25% of a size further out, so the glyphs grow and turn as they go.
    void DisplaySpiral() {
        vec2 c(Width() / 2.f, Height() / 2.f);
        float scale = std::min(Width(), Height()) / 400.f, size = 20;
        TextWarp warp = [=](vec2 q) {
            vec2 p = Spiral(q.x + 250, scale) * (1 + .25f * q.y / size);
            return vec3(c + p, 0);
        };
        GetFont(size).Draw(spiralText, ScreenMode(Width(), Height()), ink, size, warp);
    }

    // Exercise part 2: the curve, its control points, and its text one character at a time.
    void DisplayCurve() {
        UseDrawShader(camera.fullview, Width(), Height());
        std::vector<vec3> points;
        curve.Polyline(100, points);
        LineStrip(points, curveColor, 1, 1.5f);
        for (vec3 p : curve.p) Disk(p, 10, pointColor);
        // world units per text pixel: text on the curve looks its size in pixels at the curve's depth
        float unitsPerPixel =
            2 * std::fabs(camera.GetTran().z) * std::tan(Radians(camera.GetFOV() / 2)) / Height();
        // the remedy's up: the curve plane's normal, on the viewer's side
        vec3 up = curve.PlaneNormal();
        vec3 toEye = camera.Position() - curve.Point(.5f);
        if (length(up) < .5f) up = toEye;
        if (dot(up, toEye) < 0) up = -1 * up;
        bool frenet = VariantIs("curve-frenet");
        float size = TextScale() * curveTextSize;
        Font &font = GetFont(size);
        float length = curve.ArcLength(), s = .05f;
        for (const char *c = curveText; *c; c++) {
            int bytes = (*c & 0xE0) == 0xC0 ? 2 : 1;  // keep a UTF-8 pair (é) together
            std::string glyph(c, size_t(bytes));
            c += bytes - 1;
            float w = font.TextWidth(glyph, size) * unitsPerPixel;
            if (s + w > length) break;
            float t = curve.ParameterAtLength(s + w / 2);  // the character's middle sits on the curve
            mat4 frame = frenet ? curve.Frame(t) : curve.UprightFrame(t, up);
            // centred on its point, baseline 3 pixels off the curve
            mat4 m = camera.fullview * frame * Scale(unitsPerPixel) * Translate(-w / unitsPerPixel / 2, 3, 0);
            font.Draw(glyph, m, ink, size);
            s += w;
        }
    }
};

ABINITIO_DEMO(TextSizes,
              {.id = "text",
               .chapter = 17,
               .section = "17.4",
               .title = "Text: pixel positions, 3-D anchors, a spiral, and text along a Bézier curve",
               .keys = "drag: rotate (curve variants: drag a control point to move it); shift-drag: move; "
                       "wheel: dolly; R: reset",
               .variants = {{"spiral", "sec 17.3: text warped onto a spiral (figure 17-2)"},
                            {"curve", "exercise: text along a Bézier curve; no flip at the inflection"},
                            {"curve-frenet",
                             "bonus: the book's Frenet frame flips the text at the inflection"}},
               .animates = true});

}  // namespace
