// AntialiasHalves.h: what chapter 13's super-sampling and smooth-line demos share — the window split
// in two halves, each drawn into its own RenderTarget (the screen itself may already be
// multisampled, which would hide the difference) and copied to the screen pixel for pixel: at left
// single-sampled, at right with the requested 1, 2, 4 or 8 sub-pixels (clamped to GL_MAX_SAMPLES) or
// the demo's own anti-aliasing. Below each half a Magnifier (sec 11.4) shows the same window of the
// picture enlarged; dragging either source window moves both.
// Keys: 1, 2, 4, 8: sub-pixels requested; M: magnifiers on/off; the wheel turns the picture.
#pragma once
#include <algorithm>
#include <cstdio>
#include <string>

#include "abinitio/Demo.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Magnifier.h"
#include "abinitio/RenderTarget.h"
#include "abinitio/Text.h"

namespace abinitio::kit {

class AntialiasHalves : public Demo {
public:
    bool Init() override {
        copyProgram.Reset(LinkProgramViaCode(&copyVertexShader, &copyPixelShader));
        if (!copyProgram || !InitPicture()) return Fail("cannot build the shader programs");
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        emptyVao.Create();  // core profile draws need a vertex array, even with no attributes
        glBindVertexArray(0);
        VariantChanged();
        return true;
    }
    // Starts unturned, with 4 sub-pixels asked for and the magnifiers on.
    void VariantChanged() override {
        requested = 4;
        turn = 0;
        showMagnifiers = true;
        if (Width() > 0) Resize(Width(), Height());
    }
    // The two half-window targets, and the magnifiers under each half, on the picture's edge.
    void Resize(int width, int height) override {
        int half = std::max(1, width / 2);
        std::string error;
        if (!aliased.Create(half, height, 1, &error, false) ||
            !smooth.Create(half, height, requested, &error, false)) {
            if (error != targetError)
                std::fprintf(stderr, "%s\n", error.c_str());  // once; Display draws nothing
            targetError = error;
        }
        int margin = std::max(2, height / 64);
        int side = std::max(8, std::min(half - 2 * margin, int(.42f * height) - 2 * margin));
        int block = std::max(2, side / 19);
        side = side / block * block;
        for (Magnifier *m : {&magLeft, &magRight}) {
            m->blockSize = block;
            m->displaySize = int2(side, side);
        }
        magnifierY = margin;
        magLeft.srcLoc = MagnifierStart();
        magRight.srcLoc = magLeft.srcLoc + int2(half, 0);
    }
    bool Animating() const override { return false; }
    void Display(double) override {
        if (!aliased || !smooth) return;  // a target that could not be made (Resize said why)
        int half = aliased.Width();
        for (RenderTarget *t : {&aliased, &smooth}) {
            t->Bind();
            glClearColor(background.x, background.y, background.z, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            DrawPicture(t == &smooth);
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
        if (!down || !showMagnifiers) return;
        for (Magnifier *m : {&magLeft, &magRight})
            if (m->Hit(x, y)) {
                dragging = m;
                m->Down(x, y);
            }
    }
    void MouseMove(float x, float y, int) override {
        if (!dragging) return;
        dragging->Drag(x, y);
        int2 shift(aliased.Width(), 0);
        if (dragging == &magLeft)
            magRight.srcLoc = magLeft.srcLoc + shift;
        else
            magLeft.srcLoc = magRight.srcLoc - shift;
    }
    // The wheel turns the picture, two degrees a step.
    void MouseWheel(float spin, int) override { turn += 2 * spin; }
    void Key(int key, int) override {
        for (int n : {1, 2, 4, 8})
            if (key == '0' + n && n != requested) {
                requested = n;
                smooth.Create(aliased.Width(), aliased.Height(), requested, nullptr, false);
            }
        if (key == 'M') showMagnifiers = !showMagnifiers;
    }

protected:
    // Builds the programs and buffers of the picture; false if they cannot be built.
    virtual bool InitPicture() = 0;
    // Draws the picture into the bound half-window target; right: the anti-aliased half.
    virtual void DrawPicture(bool right) = 0;
    // Where the magnifiers start, in the left half's pixels: on a slanted edge.
    virtual int2 MagnifierStart() const = 0;
    // What the left half shows.
    virtual const char *LeftLabel() const { return "1 sample: aliased"; }
    // What the right half shows, or nullptr for its sub-pixel count.
    virtual const char *RightLabel() const { return nullptr; }

    // Where the picture sits in a half: centre and pixels per unit, below the label, above the
    // magnifiers.
    void PicturePlace(vec2 &centre, float &scale) const {
        float w = float(aliased.Width()), h = float(aliased.Height());
        float top = h - std::max(12.f, h / 18), bottom = .42f * h;
        centre = vec2(w / 2, (top + bottom) / 2);
        // the unit letter turned by 20 degrees spans about 2.2 units across and 2.45 up
        scale = std::min((top - bottom) / 2.45f, .92f * w / 2.2f);
    }
    int HalfWidth() const { return aliased.Width(); }
    int HalfHeight() const { return aliased.Height(); }

    float turn = 0;  // extra degrees from the wheel
    vec3 background = vec3(.12f, .13f, .17f);

private:
    // Copies an off-screen picture to the screen pixel for pixel (texelFetch: no filtering at
    // all), at offset; one triangle covers the viewport.
    static inline const char *copyVertexShader = R"(
        #version 410 core
        void main() {
            vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);
            gl_Position = vec4(p, 0, 1);
        }
    )";
    static inline const char *copyPixelShader = R"(
        #version 410 core
        uniform sampler2D image;
        uniform ivec2 offset;
        out vec4 pColor;
        void main() { pColor = texelFetch(image, ivec2(gl_FragCoord.xy) - offset, 0); }
    )";

    // Draws target t's picture at x = offset on the screen.
    void CopyToScreen(const RenderTarget &t, int offset) {
        glViewport(offset, 0, t.Width(), t.Height());
        glUseProgram(copyProgram);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, t.ColorTexture());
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
        int half = aliased.Width();
        RenderText(4, y, c, size, "%s", LeftLabel());
        int got = smooth.Samples();
        if (RightLabel())
            RenderText(half + 4, y, c, size, "%s", RightLabel());
        else if (requested <= 1)
            RenderText(half + 4, y, c, size, "1 sample: aliased");
        else if (requested > maxSamples)  // the clamp: asking for more than GL_MAX_SAMPLES is an error
            RenderText(half + 4, y, c, size, "%d asked: max %d", requested, int(maxSamples));
        else if (got != requested)  // GL may give more sub-pixels than asked, never fewer
            RenderText(half + 4, y, c, size, "%d asked: %d given", requested, got);
        else
            RenderText(half + 4, y, c, size, "%d samples", got);
    }

    Program copyProgram;
    VertexArray emptyVao;
    RenderTarget aliased, smooth;
    std::string targetError;  // why the targets could not be made, last time (printed once)
    GLint maxSamples = 1;
    int requested = 4;  // sub-pixels asked for (the right half gets min(requested, GL_MAX_SAMPLES))
    bool showMagnifiers = true;
    Magnifier magLeft, magRight;
    Magnifier *dragging = nullptr;
    int magnifierY = 4;
};

}  // namespace abinitio::kit
