// ch13_mipmap.cpp — Anti-Aliased Texture and Mipmaps (book sections 13.4-13.7, exercise 13.8 C)
// An oblique checkerboard floor receding to the horizon, in three panels: GL_NEAREST (a single texel
// per pixel: moire and scintillation far away, sec 13.4), GL_LINEAR (bilinear: smoother near, still
// aliased far) and GL_LINEAR_MIPMAP_LINEAR (sec 13.7: far squares blur to an even grey). One texture
// with glGenerateMipmap, three sampler objects. The floor slides toward the viewer with time, since
// aliasing shows most in motion.
// Differs from the book: three sampler objects (glSamplerParameteri) filter one texture, not glTexParameteri.
// Differs from the book: a checkerboard floor to the horizon stands in for the teacup of figs. 13-7 to 13-15.
// Keys and variants: see the registration below.
#include <algorithm>

#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ImageOps.h"
#include "abinitio/Text.h"
#include "abinitio/Texture.h"
#include "kit/MipmapScene.h"

using namespace abinitio;

namespace {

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

using kit::mipmap_scene::kSky;

class Mipmap : public Demo {
public:
    bool Init() override {
        floorProgram.Reset(LinkProgramViaCode(&floorVertexShader, &floorPixelShader));
        if (!floorProgram) return Fail("cannot build the shader program");
        MakeFloor();
        return true;
    }
    // Exercise C: the floor under one filter per panel (or one full-window), with labels.
    void Display(double time) override {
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
    void Key(int key, int) override {
        if (key == 'F') filterMode = (filterMode + 1) % 4;
    }

private:
    Program floorProgram;
    VertexArray floorVao;
    Buffer floorBuffer;
    Texture checker;
    Sampler samplers[3];  // GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR
    int filterMode = 0;   // 0 side by side, 1..3 one filter full-window

    // The floor square, the mipmapped checkerboard (32 x 32 black and white squares, so tiny squares
    // far away) and the three samplers that filter it.
    void MakeFloor() {
        const float s = 200;
        vec3 quad[] = {{-s, -1, s}, {s, -1, s}, {s, -1, -s}, {-s, -1, s}, {s, -1, -s}, {-s, -1, -s}};
        floorVao.Create();
        floorBuffer.Create(GL_ARRAY_BUFFER, quad, sizeof(quad));
        VertexAttribPointer(floorProgram, "point", 3, 0, size_t(0));
        glBindVertexArray(0);
        checker = LoadTexture(Checkerboard(512, 32), 0, false);  // left bound on texture unit 0
        glGenerateMipmap(GL_TEXTURE_2D);                         // sec 13.7: the blurred levels
        GLint filters[3][2] = {
            {GL_NEAREST, GL_NEAREST}, {GL_LINEAR, GL_LINEAR}, {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR}};
        for (int i = 0; i < 3; i++) {
            samplers[i].Create();
            glSamplerParameteri(samplers[i], GL_TEXTURE_MIN_FILTER, filters[i][0]);
            glSamplerParameteri(samplers[i], GL_TEXTURE_MAG_FILTER, filters[i][1]);
            glSamplerParameteri(samplers[i], GL_TEXTURE_WRAP_S, GL_REPEAT);
            glSamplerParameteri(samplers[i], GL_TEXTURE_WRAP_T, GL_REPEAT);
        }
    }
};

ABINITIO_DEMO(Mipmap, {.id = "mipmap",
                       .chapter = 13,
                       .section = "13.7",
                       .title = "Mipmaps: nearest, linear and mipmapped texture on a receding floor",
                       .keys = "F: one filter full-window (cycling nearest, linear, mipmapped)",
                       .animates = true});

}  // namespace
