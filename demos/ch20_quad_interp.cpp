// ch20_quad_interp.cpp — Quad Interpolation (book section 20.3, Hormann & Tarini's quad rasterizer)
// The same skewed, tilted quad twice, its four corners sent as one GL_LINES_ADJACENCY primitive to a
// geometry shader that emits the two triangles (0, 1, 3) and (1, 2, 3). Left: the rasterizer interpolates
// each triangle's corners on its own, so with three dark corners and one bright one the first triangle
// is uniformly dark and the gradient breaks along the diagonal 1-3 (a C1 crease). Right: every vertex also
// carries all four corners (flat), and the pixel shader computes Hormann–Tarini generalized barycentric
// weights of the pixel with respect to the projected quad (in double precision), divides them by each
// corner's w for perspective correction, and interpolates bilinearly: no diagonal to be seen.
// Keys and variants: see the registration below.
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ImageOps.h"
#include "abinitio/Texture.h"

using namespace abinitio;

namespace {

const vec3 background(.18f, .2f, .24f);

const char *vertexShader = R"(
    #version 410 core
    in vec3 point, color;
    in vec2 uv;
    uniform mat4 modelview, persp;
    out vec3 vColor;
    out vec2 vUv;
    void main() {
        gl_Position = persp * modelview * vec4(point, 1);
        vColor = color;
        vUv = uv;
    }
)";

// The book's geometry shader, with colours beside the uvs.
const char *geometryShader = R"(
    #version 410 core
    layout (lines_adjacency) in;                    // 1 quad in
    layout (triangle_strip, max_vertices = 6) out;  // 2 triangles out
    in vec3 vColor[];
    in vec2 vUv[];
    out vec3 gColor;
    out vec2 gUv;
    flat out vec4 gpos0, gpos1, gpos2, gpos3;  // the same for every vertex
    flat out vec3 gcolor0, gcolor1, gcolor2, gcolor3;
    flat out vec2 guv0, guv1, guv2, guv3;
    void EmitPoint(int i) {
        gColor = vColor[i];
        gUv = vUv[i];
        gl_Position = gl_in[i].gl_Position;
        gpos0 = gl_in[0].gl_Position; gpos1 = gl_in[1].gl_Position;
        gpos2 = gl_in[2].gl_Position; gpos3 = gl_in[3].gl_Position;
        gcolor0 = vColor[0]; gcolor1 = vColor[1]; gcolor2 = vColor[2]; gcolor3 = vColor[3];
        guv0 = vUv[0]; guv1 = vUv[1]; guv2 = vUv[2]; guv3 = vUv[3];
        EmitVertex();
    }
    void main() {
        EmitPoint(0); EmitPoint(1); EmitPoint(3); EndPrimitive();  // triangle 1
        EmitPoint(1); EmitPoint(2); EmitPoint(3); EndPrimitive();  // triangle 2
    }
)";

const char *pixelShader = R"(
    #version 410 core
    in vec3 gColor;
    in vec2 gUv;
    flat in vec4 gpos0, gpos1, gpos2, gpos3;
    flat in vec3 gcolor0, gcolor1, gcolor2, gcolor3;
    flat in vec2 guv0, guv1, guv2, guv3;
    uniform sampler2D image;
    uniform vec4 vp;  // viewport
    uniform bool bilinear = true, textured = false;
    out vec4 pColor;
    double Cross2d(dvec2 a, dvec2 b) { return a.x * b.y - a.y * b.x; }
    // Hormann-Tarini weights of NDC point p with respect to the projected corners.
    dvec4 BarycentricWeights(dvec2 p) {
        double w[4] = double[4](gpos0.w, gpos1.w, gpos2.w, gpos3.w), r[4], t[4], u[4];
        dvec2 v[4] = dvec2[4](dvec2(gpos0.xy) / w[0], dvec2(gpos1.xy) / w[1],
                              dvec2(gpos2.xy) / w[2], dvec2(gpos3.xy) / w[3]), s[4];
        for (int i = 0; i < 4; i++) {
            s[i] = v[i] - p;
            r[i] = length(s[i]) * sign(w[i]);
        }
        for (int i = 0; i < 4; i++) {
            double A = Cross2d(s[i], s[(i + 1) % 4]), D = dot(s[i], s[(i + 1) % 4]);
            t[i] = (r[i] * r[(i + 1) % 4] - D) / A;
        }
        for (int i = 0; i < 4; i++) u[i] = (t[(i + 3) % 4] + t[i]) / r[i];
        return dvec4(u[0], u[1], u[2], u[3]) / (u[0] + u[1] + u[2] + u[3]);
    }
    // Perspective-corrected corner weights of this pixel: the weights over each corner's w, normalized.
    vec4 Weights() {
        dvec2 p = dvec2(2 * (gl_FragCoord.x - vp[0]) / vp[2] - 1, 2 * (gl_FragCoord.y - vp[1]) / vp[3] - 1);
        dvec4 wt = BarycentricWeights(p);
        dvec4 f = wt / dvec4(gpos0.w, gpos1.w, gpos2.w, gpos3.w);
        return vec4(f / (f[0] + f[1] + f[2] + f[3]));
    }
    void main() {
        vec3 color = gColor;
        vec2 uv = gUv;
        if (bilinear) {
            vec4 f = Weights();
            color = f[0] * gcolor0 + f[1] * gcolor1 + f[2] * gcolor2 + f[3] * gcolor3;
            uv = f[0] * guv0 + f[1] * guv1 + f[2] * guv2 + f[3] * guv3;
        }
        pColor = vec4(textured ? texture(image, uv).rgb : color, 1);
    }
)";

// A skewed trapezoid, counter-clockwise; three dark corners and a bright one (fig. 20-14).
struct Corner {
    vec3 point, color;
    vec2 uv;
};
const Corner corners[4] = {{{-1, -1, 0}, {.05f, .05f, .2f}, {0, 0}},
                           {{1, -1, 0}, {.05f, .05f, .2f}, {1, 0}},
                           {{.4f, 1, 0}, {1, .95f, .6f}, {1, 1}},
                           {{-.8f, .6f, 0}, {.05f, .05f, .2f}, {0, 1}}};

class QuadInterp : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, nullptr, &geometryShader, &pixelShader));
        if (!program) return Fail("quad-interp shaders: " + LastShaderError());
        vao.Create();
        vbo.Create(GL_ARRAY_BUFFER, corners, sizeof(corners));
        VertexAttribPointer(program, "point", 3, sizeof(Corner), offsetof(Corner, point));
        VertexAttribPointer(program, "color", 3, sizeof(Corner), offsetof(Corner, color));
        VertexAttribPointer(program, "uv", 2, sizeof(Corner), offsetof(Corner, uv));
        glBindVertexArray(0);
        texture = LoadTexture(Checkerboard(256, 8, vec3(1, 1, 1), vec3(.1f, .2f, .6f)), 0, true);
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // The quad left (two triangles) and right (bilinear), each tilted back for perspective.
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        SetUniform(program, "image", 0);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "vp", vec4(0, 0, float(Width()), float(Height())));
        SetUniform(program, "textured", VariantIs("textured"));
        vao.Bind();
        for (int side = 0; side < 2; side++) {
            mat4 model = Translate(side ? .95f : -.95f, 0, 0) * RotateX(-40) * Scale(.8f);
            SetUniform(program, "modelview", camera.modelview * model);
            SetUniform(program, "bilinear", side == 1);
            glDrawArrays(GL_LINES_ADJACENCY, 0, 4);
        }
        glBindVertexArray(0);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }

private:
    Program program;
    VertexArray vao;
    Buffer vbo;
    Texture texture;
    Camera camera{1, 1, vec3(0, 0, 0), vec3(0, 0, -7.5f), 30};
};

ABINITIO_DEMO(
    QuadInterp,
    {.id = "quad-interp",
     .chapter = 20,
     .section = "20.3",
     .title =
         "Quad interpolation: two triangles (left) vs Hormann-Tarini bilinear, perspective-correct (right)",
     .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly",
     .variants = {
         {"textured",
          "a checkerboard through the uvs: bent at the diagonal on the left, smooth rows on the right"}}});

}  // namespace
