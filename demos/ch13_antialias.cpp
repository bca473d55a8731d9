// ch13_antialias.cpp — Anti-Aliasing (book sections 13.1-13.7, exercises 13.8 A-C)
// Default: exercise A — the colourful letter of exercise 4.5, turned 20 degrees so its edges are
// slanted, drawn twice: the left half of the window single-sampled (every pixel is letter or
// background, so its edges staircase, sec 13.2), the right half super-sampled (multisampled) with the
// requested 1, 2, 4 or 8 sub-pixels, clamped to GL_MAX_SAMPLES (the clamp is printed: llvmpipe
// allows 4). Each half is rendered into its own framebuffer object (the screen itself may already be
// multisampled, which would hide the difference) and copied to the screen pixel for pixel. Below each
// half a Magnifier (sec 11.4) shows the same window of the letter's stem edge enlarged: blocks of
// two values at left, graded blends at right.
// Exercise B: the wire cube of chapter 7 drawn with one-pixel GL_LINES, aliased at left; at right
// coverage-blended (sec 13.3: GL_LINE_SMOOTH with GL_BLEND and SRC_ALPHA, ONE_MINUS_SRC_ALPHA,
// multisampling off), or super-sampled instead, magnified as above.
// Exercise C: an oblique checkerboard floor receding to the horizon, in three
// panels: GL_NEAREST (a single texel per pixel: moire and scintillation far away, sec 13.4),
// GL_LINEAR (bilinear: smoother near, still aliased far) and GL_LINEAR_MIPMAP_LINEAR (sec 13.7:
// far squares blur to an even grey). One texture with glGenerateMipmap, three sampler objects.
// The floor slides toward the viewer with time, since aliasing shows most in motion; one filter can
// fill the window instead (cycling nearest, linear, mipmapped, side by side).
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/Demo.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ImageOps.h"
#include "abinitio/Magnifier.h"
#include "abinitio/Text.h"
#include "abinitio/Texture.h"
#include "kit/Cube.h"
#include "kit/Letter.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// The letter (exercise 4.5): 2-D points with per-vertex colours under a pixel-space view.
const char *letterVertexShader = R"(
    #version 410 core
    in vec2 point;
    in vec3 color;
    out vec3 vColor;
    uniform mat4 view;
    void main() {
        gl_Position = view * vec4(point, 0, 1);
        vColor = color;
    }
)";
const char *letterPixelShader = R"(
    #version 410 core
    in vec3 vColor;
    out vec4 pColor;
    void main() { pColor = vec4(vColor, 1); }
)";

// The wire cube: one colour; alpha 1, which GL_LINE_SMOOTH multiplies by the pixel's coverage.
const char *lineVertexShader = R"(
    #version 410 core
    in vec3 point;
    uniform mat4 view;
    void main() { gl_Position = view * vec4(point, 1); }
)";
const char *linePixelShader = R"(
    #version 410 core
    uniform vec3 color;
    out vec4 pColor;
    void main() { pColor = vec4(color, 1); }
)";

// Copies an off-screen picture to the screen pixel for pixel (texelFetch: no filtering at all), at
// offset; one triangle covers the viewport.
const char *copyVertexShader = R"(
    #version 410 core
    void main() {
        vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);
        gl_Position = vec4(p, 0, 1);
    }
)";
const char *copyPixelShader = R"(
    #version 410 core
    uniform sampler2D image;
    uniform ivec2 offset;
    out vec4 pColor;
    void main() { pColor = texelFetch(image, ivec2(gl_FragCoord.xy) - offset, 0); }
)";

// The floor: a large square in the y = -1 plane, its uv in checkerboard tiles, slid by uvOffset.
const char *floorVertexShader = R"(
    #version 410 core
    in vec3 point;
    out vec2 vUv;
    uniform mat4 view;
    uniform float tileSize = 4, uvOffset = 0;
    void main() {
        gl_Position = view * vec4(point, 1);
        vUv = vec2(point.x, point.z) / tileSize + vec2(0, uvOffset);
    }
)";
const char *floorPixelShader = R"(
    #version 410 core
    in vec2 vUv;
    out vec4 pColor;
    uniform sampler2D textureImage;
    void main() { pColor = vec4(texture(textureImage, vUv).rgb, 1); }
)";

const vec3 kBackground(.12f, .13f, .17f), kSky(.45f, .6f, .8f), kLineColor(1, 1, 1);
constexpr float kLetterDegrees = 20;  // turned so that the letter's straight edges are slanted
const int kSampleChoices[] = {1, 2, 4, 8};

// A colour target of its own: single-sampled (a texture) or multisampled (a renderbuffer resolved
// into a texture by glBlitFramebuffer, as Headless.h's OffscreenTarget does).
struct Target {
    Framebuffer fbo, resolveFbo;
    Renderbuffer msaaColor;
    Texture texture;
    int width = 0, height = 0, samples = 0;  // samples: what GL actually allocated (0: single)

    // (Re)creates a w x h target with the given sub-pixels (<= 1: single-sampled).
    void Create(int w, int h, int requestedSamples) {
        width = w, height = h, samples = 0;
        GLuint id = 0;
        glGenTextures(1, &id);
        texture.Reset(id);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glGenFramebuffers(1, &id);
        resolveFbo.Reset(id);
        glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
        fbo.Reset();
        msaaColor.Reset();
        if (requestedSamples > 1) {
            glGenRenderbuffers(1, &id);
            msaaColor.Reset(id);
            glBindRenderbuffer(GL_RENDERBUFFER, msaaColor);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, requestedSamples, GL_RGBA8, w, h);
            // GL may give more sub-pixels than asked (never fewer): report what it gave
            glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
            glBindRenderbuffer(GL_RENDERBUFFER, 0);
            glGenFramebuffers(1, &id);
            fbo.Reset(id);
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColor);
        }
    }
    // Binds the framebuffer to draw into, with a w x h viewport.
    void Bind() const {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo ? GLuint(fbo) : GLuint(resolveFbo));
        glViewport(0, 0, width, height);
    }
    // Averages the sub-pixels into the texture (nothing to do when single-sampled).
    void Resolve() const {
        if (!fbo) return;
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
};

class Antialias : public Demo {
public:
    bool Init() override {
        letterProgram.Reset(LinkProgramViaCode(&letterVertexShader, &letterPixelShader));
        lineProgram.Reset(LinkProgramViaCode(&lineVertexShader, &linePixelShader));
        copyProgram.Reset(LinkProgramViaCode(&copyVertexShader, &copyPixelShader));
        floorProgram.Reset(LinkProgramViaCode(&floorVertexShader, &floorPixelShader));
        if (!letterProgram || !lineProgram || !copyProgram || !floorProgram)
            return Fail("cannot build the shader programs");
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        MakeLetter();
        MakeCube();
        MakeFloor();
        emptyVao.Create();  // core profile draws need a vertex array, even with no attributes
        glBindVertexArray(0);
        VariantChanged();
        return true;
    }
    // Each variant starts unturned, with 4 sub-pixels asked for and the magnifiers on.
    void VariantChanged() override {
        requested = 4;
        turn = 0;
        rightMultisampled = false;
        showMagnifiers = true;
        filterMode = 0;
        if (Width() > 0) Resize(Width(), Height());
    }
    // The two half-window targets, and the magnifiers under each half, on the letter's stem edge.
    void Resize(int width, int height) override {
        int half = std::max(1, width / 2);
        aliased.Create(half, height, 1);
        smooth.Create(half, height, std::min(requested, maxSamples));
        int margin = std::max(2, height / 64);
        int side = std::max(8, std::min(half - 2 * margin, int(.42f * height) - 2 * margin));
        int block = std::max(2, side / 19);
        side = side / block * block;
        for (Magnifier *m : {&magLeft, &magRight}) {
            m->blockSize = block;
            m->displaySize = int2(side, side);
        }
        magnifierY = margin;
        magLeft.srcLoc = VariantIs("lines") ? CubeEdgePoint() : StemEdgePoint();
        magRight.srcLoc = magLeft.srcLoc + int2(half, 0);
    }
    // Only the mipmap floors move with time; the line and letter comparisons hold still.
    bool Animating() const override { return VariantIs("mipmap"); }
    void Display(double time) override {
        if (VariantIs("mipmap")) {
            DisplayFloors(time);
            return;
        }
        int half = aliased.width;
        // left: single-sampled; right: multisampled, or coverage-blended lines
        for (Target *t : {&aliased, &smooth}) {
            t->Bind();
            glClearColor(kBackground.x, kBackground.y, kBackground.z, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            bool right = t == &smooth;
            if (VariantIs("lines"))
                DrawCube(right && !rightMultisampled);
            else
                DrawLetter();
            t->Resolve();
        }
        BindDefaultFramebuffer();
        glViewport(0, 0, Width(), Height());
        glDisable(GL_DEPTH_TEST);
        CopyToScreen(aliased, 0);
        CopyToScreen(smooth, half);
        Labels();
        if (showMagnifiers) {
            // both read the composed screen, so each shows exactly what its half shows
            magLeft.Display(int2(magnifierY, magnifierY), Width(), Height());
            magRight.Display(int2(half + magnifierY, magnifierY), Width(), Height());
        }
    }
    // Picks a magnifier's source window (both move together, a half-window apart).
    void MouseButton(float x, float y, int, bool down, int) override {
        dragging = nullptr;
        if (!down || !showMagnifiers || VariantIs("mipmap")) return;
        for (Magnifier *m : {&magLeft, &magRight})
            if (m->Hit(x, y)) {
                dragging = m;
                m->Down(x, y);
            }
    }
    void MouseMove(float x, float y, int) override {
        if (!dragging) return;
        dragging->Drag(x, y);
        int2 shift(aliased.width, 0);
        if (dragging == &magLeft)
            magRight.srcLoc = magLeft.srcLoc + shift;
        else
            magLeft.srcLoc = magRight.srcLoc - shift;
    }
    // The wheel turns the letter or the cube, two degrees a step.
    void MouseWheel(float spin, int) override { turn += 2 * spin; }
    void Key(int key, int) override {
        for (int n : kSampleChoices)
            if (key == '0' + n && n != requested) {
                requested = n;
                smooth.Create(aliased.width, aliased.height, std::min(requested, maxSamples));
            }
        if (key == 'S') rightMultisampled = !rightMultisampled;
        if (key == 'M') showMagnifiers = !showMagnifiers;
        if (key == 'F') filterMode = (filterMode + 1) % 4;
    }

private:
    Program letterProgram, lineProgram, copyProgram, floorProgram;
    VertexArray letterVao, cubeVao, floorVao, emptyVao;
    Buffer letterBuffer, letterElements, cubeBuffer, cubeElements, floorBuffer;
    Texture checker;
    Sampler samplers[3];  // GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR
    int nCubeEdges = 0;
    std::vector<vec2> letterPoints;
    Target aliased, smooth;
    GLint maxSamples = 1;
    int requested = 4;  // sub-pixels asked for (the right half gets min(requested, GL_MAX_SAMPLES))
    float turn = 0;     // extra degrees from the wheel
    bool rightMultisampled = false, showMagnifiers = true;
    int filterMode = 0;  // mipmap: 0 side by side, 1..3 one filter full-window
    Magnifier magLeft, magRight;
    Magnifier *dragging = nullptr;
    int magnifierY = 4;

    // The letter's points and colours in one buffer, its triangles in another.
    void MakeLetter() {
        letterPoints = letter::UnitPoints(1);
        letterVao.Create();
        size_t sizePts = letterPoints.size() * sizeof(vec2), sizeCol = sizeof(letter::colors);
        letterBuffer.Create(GL_ARRAY_BUFFER, nullptr, sizePts + sizeCol);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sizePts), letterPoints.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sizePts), GLsizeiptr(sizeCol), letter::colors);
        letterElements.Create(GL_ELEMENT_ARRAY_BUFFER, letter::triangles, sizeof(letter::triangles));
        VertexAttribPointer(letterProgram, "point", 2, 0, size_t(0));
        VertexAttribPointer(letterProgram, "color", 3, 0, sizePts);
        glBindVertexArray(0);
    }
    // The cube's 12 edges (each face's four, every edge shared by two faces kept once).
    void MakeCube() {
        std::vector<int2> edges;
        for (const int4 &f : cube::faces)
            for (int k = 0; k < 4; k++) {
                int a = f[k], b = f[(k + 1) % 4];
                bool seen = false;
                for (int2 e : edges) seen = seen || (e.i1 == b && e.i2 == a) || (e.i1 == a && e.i2 == b);
                if (!seen) edges.push_back(int2(a, b));
            }
        nCubeEdges = int(edges.size());
        cubeVao.Create();
        cubeBuffer.Create(GL_ARRAY_BUFFER, cube::points, sizeof(cube::points));
        cubeElements.Create(GL_ELEMENT_ARRAY_BUFFER, edges.data(), edges.size() * sizeof(int2));
        VertexAttribPointer(lineProgram, "point", 3, 0, size_t(0));
        glBindVertexArray(0);
    }
    // The floor square, the mipmapped checkerboard (32 x 32 black and white squares, so tiny squares
    // far away) and the three samplers that filter it.
    void MakeFloor() {
        const float s = 200;
        vec3 quad[] = {{-s, -1, s}, {s, -1, s}, {s, -1, -s}, {-s, -1, s}, {s, -1, -s}, {-s, -1, -s}};
        floorVao.Create();
        floorBuffer.Create(GL_ARRAY_BUFFER, quad, sizeof(quad));
        VertexAttribPointer(floorProgram, "point", 3, 0, size_t(0));
        glBindVertexArray(0);
        checker = LoadTexture(Checkerboard(512, 32), 0, true);  // glGenerateMipmap (sec 13.7)
        GLint filters[3][2] = {
            {GL_NEAREST, GL_NEAREST}, {GL_LINEAR, GL_LINEAR}, {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR}};
        for (int i = 0; i < 3; i++) {
            GLuint id = 0;
            glGenSamplers(1, &id);
            samplers[i].Reset(id);
            glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, filters[i][0]);
            glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, filters[i][1]);
            glSamplerParameteri(id, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glSamplerParameteri(id, GL_TEXTURE_WRAP_T, GL_REPEAT);
        }
    }

    // Where the letter sits in a half: centre and pixels per unit, below the label, above the magnifier.
    void LetterPlace(vec2 &centre, float &scale) const {
        float w = float(aliased.width), h = float(aliased.height);
        float top = h - std::max(12.f, h / 18), bottom = .42f * h;
        centre = vec2(w / 2, (top + bottom) / 2);
        // the unit letter turned by 20 degrees spans about 2.2 units across and 2.45 up
        scale = std::min((top - bottom) / 2.45f, .92f * w / 2.2f);
    }
    mat4 LetterModel() const {
        vec2 c;
        float s;
        LetterPlace(c, s);
        return Translate(c.x, c.y, 0) * RotateZ(kLetterDegrees + turn) * Scale(s);
    }
    // The middle of the stem's long left edge (vertices 0 to 9) in the left half's pixels.
    int2 StemEdgePoint() const {
        vec2 m = .5f * (letterPoints[0] + letterPoints[9]);
        vec4 p = LetterModel() * vec4(m.x, m.y, 0, 1);
        return int2(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    void DrawLetter() {
        glUseProgram(letterProgram);
        SetUniform(letterProgram, "view", ScreenMode(aliased.width, aliased.height) * LetterModel());
        letterVao.Bind();
        glDrawElements(GL_TRIANGLES, 3 * letter::nTriangles, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }

    // The cube turned to show three faces, in perspective, in a half's upper part.
    mat4 CubeView() const {
        vec2 c;
        float s;
        LetterPlace(c, s);
        float w = float(aliased.width), h = float(aliased.height);
        // a square picture of the cube (aspect 1), placed where the letter would be: in clip space,
        // scaled to 2.2 letter units across and moved to the letter's centre
        float side = 2.2f * s;
        mat4 place = Translate(2 * c.x / w - 1, 2 * c.y / h - 1, 0) * Scale(side / w, side / h, 1);
        mat4 modelview = Translate(0, 0, -6) * RotateX(20) * RotateY(-30 + turn);
        return place * Perspective(30, 1, .1f, 20) * modelview;
    }
    // A point on the cube's front bottom edge (y = -1, z = 1), slanted in the picture, for the
    // magnifier to start on.
    int2 CubeEdgePoint() const {
        vec4 a = CubeView() * vec4(-.3f, -1, 1, 1);
        vec2 p((a.x / a.w + 1) * aliased.width / 2, (a.y / a.w + 1) * aliased.height / 2);
        return int2(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    // One-pixel lines; smooth: coverage-blended (sec 13.3) instead of aliased or multisampled.
    void DrawCube(bool smoothLines) {
        if (smoothLines) {
            glDisable(GL_MULTISAMPLE);  // else multisample overrides blend
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glEnable(GL_LINE_SMOOTH);
        }
        glUseProgram(lineProgram);
        SetUniform(lineProgram, "view", CubeView());
        SetUniform(lineProgram, "color", kLineColor);
        cubeVao.Bind();
        glDrawElements(GL_LINES, 2 * nCubeEdges, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glDisable(GL_LINE_SMOOTH);
        glDisable(GL_BLEND);
        glEnable(GL_MULTISAMPLE);
    }

    // Draws target t's picture at x = offset on the screen.
    void CopyToScreen(const Target &t, int offset) {
        glViewport(offset, 0, t.width, t.height);
        glUseProgram(copyProgram);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, t.texture);
        SetUniform(copyProgram, "image", 0);
        SetUniform(copyProgram, "offset", int2(offset, 0));
        emptyVao.Bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glViewport(0, 0, Width(), Height());
    }
    // What each half shows, and the clamp of the sub-pixels asked for to what GL allows.
    void Labels() {
        float size = std::clamp(Height() / 28.f, 7.f, 14.f), y = Height() - size - 2;
        vec3 c(1, 1, .8f);
        int half = aliased.width;
        bool lines = VariantIs("lines");
        RenderText(4, y, c, size, lines ? "aliased lines" : "1 sample: aliased");
        if (lines && !rightMultisampled) {
            RenderText(half + 4, y, c, size, "GL_LINE_SMOOTH + blend");
            return;
        }
        int got = smooth.samples;
        if (requested <= 1)
            RenderText(half + 4, y, c, size, "1 sample: aliased");
        else if (requested > maxSamples)  // the clamp: asking for more than GL_MAX_SAMPLES is an error
            RenderText(half + 4, y, c, size, "%d asked: max %d", requested, int(maxSamples));
        else if (got != requested)  // GL may give more sub-pixels than asked, never fewer
            RenderText(half + 4, y, c, size, "%d asked: %d given", requested, got);
        else
            RenderText(half + 4, y, c, size, "%d samples", got);
    }

    // Exercise C: the floor under one filter per panel (or one full-window), with labels.
    void DisplayFloors(double time) {
        glClearColor(kSky.x, kSky.y, kSky.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        const char *names[] = {"GL_NEAREST", "GL_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"};
        int first = filterMode == 0 ? 0 : filterMode - 1, n = filterMode == 0 ? 3 : 1;
        int panel = std::max(1, Width() / n);
        for (int i = 0; i < n; i++) {
            int filter = first + i;
            glViewport(i * panel, 0, panel, Height());
            // eye 1 above the floor, looking 8 degrees down: the horizon above the middle
            mat4 view = Perspective(45, float(panel) / Height(), .05f, 400) * RotateX(8);
            glUseProgram(floorProgram);
            SetUniform(floorProgram, "view", view);
            SetUniform(floorProgram, "uvOffset", float(.25 * time));
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, checker);
            glBindSampler(0, samplers[filter]);
            SetUniform(floorProgram, "textureImage", 0);
            floorVao.Bind();
            glDrawArrays(GL_TRIANGLES, 0, 6);
            glBindVertexArray(0);
            glBindSampler(0, 0);
            float size = std::clamp(std::min(Height() / 28.f, panel / 14.f), 5.f, 14.f);
            RenderText(4, Height() - size - 2, vec3(0, 0, 0), size, "%s", names[filter]);
        }
        glViewport(0, 0, Width(), Height());
        // sky-coloured seams between the panels
        UseDrawShader(ScreenMode(Width(), Height()), Width(), Height());
        for (int i = 1; i < n; i++)
            Line(vec2(float(i * panel), 0), vec2(float(i * panel), float(Height())), 2, kSky);
    }
};

ABINITIO_DEMO(
    Antialias,
    {.id = "antialias",
     .chapter = 13,
     .section = "13.2",
     .title = "Anti-aliasing: super-sampling, smooth lines, mipmaps",
     .keys = "1/2/4/8: sub-pixels requested (clamped to GL_MAX_SAMPLES); M: magnifiers; "
             "drag a magnifier's yellow source window (moves both); wheel: turn the letter or cube; "
             "S (lines): smooth lines or super-sampling at right; F (mipmap): one "
             "filter full-window",
     .variants = {{"lines", "exercise B, sec 13.3: aliased vs coverage-blended (GL_LINE_SMOOTH) lines"},
                  {"mipmap", "exercise C, sec 13.4-13.7: nearest, linear and mipmapped texture"}},
     .animates = true});

}  // namespace
