// ch20_quad_interp.cpp — Quad Interpolation (book section 20.3, Hormann & Tarini's quad rasterizer)
// The same skewed, tilted quad twice, its four corners sent as one GL_LINES_ADJACENCY primitive to a
// geometry shader that emits the two triangles (0, 1, 3) and (1, 2, 3). Left: the rasterizer interpolates
// each triangle's corners on its own, so with three dark corners and one bright one the first triangle
// is uniformly dark and the gradient breaks along the diagonal 1-3 (a C1 crease). Right: every vertex also
// carries all four corners (flat), and the pixel shader computes Hormann–Tarini generalized barycentric
// weights of the pixel with respect to the projected quad (in double precision), divides them by each
// corner's w for perspective correction, and interpolates bilinearly: no diagonal to be seen.
// Differs from the book: BarycentricWeights gives a polar quad's point-edge the limit tan(0/2) = 0, not 0/0.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ImageOps.h"
#include "abinitio/Texture.h"
#include "kit/QuadInterpScene.h"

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
    uniform bool bilinear = true, textured = false, perspectiveCorrect = true;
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
            // an edge shrunk to a point (a quad at a pole) spans no angle: its tan(angle/2) is 0
            t[i] = A == 0 && D > 0 ? 0 : (r[i] * r[(i + 1) % 4] - D) / A;
        }
        for (int i = 0; i < 4; i++) u[i] = (t[(i + 3) % 4] + t[i]) / r[i];
        return dvec4(u[0], u[1], u[2], u[3]) / (u[0] + u[1] + u[2] + u[3]);
    }
    // Perspective-corrected corner weights of this pixel: the weights over each corner's w, normalized.
    vec4 Weights() {
        dvec2 p = dvec2(2 * (gl_FragCoord.x - vp[0]) / vp[2] - 1, 2 * (gl_FragCoord.y - vp[1]) / vp[3] - 1);
        dvec4 wt = BarycentricWeights(p);
        dvec4 f = perspectiveCorrect ? wt / dvec4(gpos0.w, gpos1.w, gpos2.w, gpos3.w) : wt;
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
        pColor = vec4(textured ? color * texture(image, uv).rgb : color, 1);
    }
)";

// A quad corner: position, colour (the colour multiplies the texture where there is one) and uv.
struct Corner {
    vec3 point, color;
    vec2 uv;
};
// A skewed trapezoid, counter-clockwise; three dark corners and a bright one (fig. 20-14).
const Corner trapezoid[4] = {{{-1, -1, 0}, {.05f, .05f, .2f}, {0, 0}},
                             {{1, -1, 0}, {.05f, .05f, .2f}, {1, 0}},
                             {{.4f, 1, 0}, {1, .95f, .6f}, {1, 1}},
                             {{-.8f, .6f, 0}, {.05f, .05f, .2f}, {0, 1}}};
// The same corners in white, for the checkerboard.
const Corner whiteTrapezoid[4] = {{{-1, -1, 0}, {1, 1, 1}, {0, 0}},
                                  {{1, -1, 0}, {1, 1, 1}, {1, 0}},
                                  {{.4f, 1, 0}, {1, 1, 1}, {1, 1}},
                                  {{-.8f, .6f, 0}, {1, 1, 1}, {0, 1}}};
// A unit square with the whole texture on it (fig. 20-13).
const Corner square[4] = {{{-1, -1, 0}, {1, 1, 1}, {0, 0}},
                          {{1, -1, 0}, {1, 1, 1}, {1, 0}},
                          {{1, 1, 0}, {1, 1, 1}, {1, 1}},
                          {{-1, 1, 0}, {1, 1, 1}, {0, 1}}};
constexpr int kSphereSlices = 16, kSphereStacks = 16;    // quads around and pole to pole
const vec3 kSphereLight = normalize(vec3(.3f, 1, .6f));  // object space: over the pole, toward the viewer

// The unit sphere as (kSphereStacks + 1) rows of (kSphereSlices + 1) corners, north pole (+y) first,
// each lit by kSphereLight (diffuse, per vertex), with uv running once round and pole to pole.
std::vector<Corner> SphereCorners() {
    std::vector<Corner> corners;
    for (int j = 0; j <= kSphereStacks; j++)
        for (int i = 0; i <= kSphereSlices; i++) {
            float phi = Pi * j / kSphereStacks, theta = 2 * Pi * i / kSphereSlices;
            vec3 n(std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta));
            float shade = .25f + .75f * std::max(0.f, dot(n, kSphereLight));
            corners.push_back({n, vec3(shade), vec2(float(i) / kSphereSlices, 1 - float(j) / kSphereStacks)});
        }
    return corners;
}
// Four corners per quad, counter-clockwise from outside, the pole row's two pole corners last (2, 3):
// so the triangle (1, 2, 3) of a polar quad is the degenerate one.
std::vector<int> SphereQuads() {
    std::vector<int> quads;
    for (int j = 0; j < kSphereStacks; j++)
        for (int i = 0; i < kSphereSlices; i++) {
            int upper = j * (kSphereSlices + 1) + i, lower = upper + kSphereSlices + 1;
            if (j == kSphereStacks - 1)  // the south pole is the lower row: start there
                for (int k : {upper + 1, upper, lower, lower + 1}) quads.push_back(k);
            else
                for (int k : {lower, lower + 1, upper + 1, upper}) quads.push_back(k);
        }
    return quads;
}

class QuadInterp : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, nullptr, &geometryShader, &pixelShader));
        if (!program) return Fail("quad-interp shaders: " + LastShaderError());
        VariantChanged();
        return true;
    }
    // Each variant buffers its own quads and texture.
    void VariantChanged() override {
        std::vector<Corner> corners(std::begin(trapezoid), std::end(trapezoid));
        std::vector<int> quads = {0, 1, 2, 3};
        if (VariantIs("textured")) corners.assign(std::begin(whiteTrapezoid), std::end(whiteTrapezoid));
        if (VariantIs("perspective")) corners.assign(std::begin(square), std::end(square));
        if (VariantIs("sphere")) corners = SphereCorners(), quads = SphereQuads();
        vao.Create();
        vbo.Create(GL_ARRAY_BUFFER, corners.data(), corners.size() * sizeof(Corner));
        ebo.Create(GL_ELEMENT_ARRAY_BUFFER, quads.data(), quads.size() * sizeof(int));
        VertexAttribPointer(program, "point", 3, sizeof(Corner), offsetof(Corner, point));
        VertexAttribPointer(program, "color", 3, sizeof(Corner), offsetof(Corner, color));
        VertexAttribPointer(program, "uv", 2, sizeof(Corner), offsetof(Corner, uv));
        glBindVertexArray(0);
        nIndices = int(quads.size());
        int squares = VariantIs("sphere") ? 2 * kSphereSlices : 8;
        texture = LoadTexture(Checkerboard(512, squares, vec3(1, 1, 1), vec3(.1f, .2f, .6f)), 0, true);
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // The quad (or sphere) left and right, each tilted for perspective: left two triangles (or, in the
    // perspective variant, bilinear without the correction), right bilinear and perspective-correct.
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
        SetUniform(program, "textured", !VariantIs(""));
        vao.Bind();
        for (int side = 0; side < 2; side++) {
            SetUniform(program, "modelview", camera.modelview * Model(side));
            SetUniform(program, "bilinear", side == 1 || VariantIs("perspective"));
            SetUniform(program, "perspectiveCorrect", side == 1);
            glDrawElements(GL_LINES_ADJACENCY, nIndices, GL_UNSIGNED_INT, nullptr);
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
    Buffer vbo, ebo;
    Texture texture;
    int nIndices = 0;
    Camera camera = kit::quad_interp_scene::StartCamera();

    // Where each side's quad stands (side 0 left, 1 right), tilted back: the sphere with its pole
    // tipped toward the viewer, the square of the perspective variant steep and near.
    mat4 Model(int side) const {
        float x = side ? .95f : -.95f;
        if (VariantIs("sphere")) return Translate(x, 0, 0) * RotateX(50) * Scale(.85f);
        if (VariantIs("perspective")) return Translate(.5f * x, .1f, 3) * RotateX(-72) * Scale(.32f, 1.2f, 1);
        return Translate(x, 0, 0) * RotateX(-40) * Scale(.8f);
    }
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
         {"textured", "a checkerboard through the uvs: bent at the diagonal on the left only"},
         {"sphere", "fig. 20-12: a textured sphere's quads near its pole, triangles vs bilinear"},
         {"perspective", "fig. 20-13: bilinear without (left) and with (right) perspective correction"}}});

}  // namespace
