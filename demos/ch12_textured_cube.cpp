// ch12_textured_cube.cpp — Multiple Colored Lights (book section 12.4, figure 12-8)
// The cube as 24 vertices, 4 per face (sec. 9.2), each face carrying the whole image (uvs 0-1 at its
// corners: the photo assets/textures/chelsea.png), shaded one-sided per pixel: a surface facing away
// from a light gets no light from it. Three local lights fixed in eye space — red, green and blue —
// compensate for the dimmer one-sided shading; each adds white diffuse light and a specular highlight
// in its own colour. The lights are shown as small disks of their colour.
// The default has both texture and highlights (figure 12-8 right).
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Texture.h"
#include "kit/Cube.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// Point and normal to eye space; uv passed through.
const char *vertexShader = R"(
    #version 410 core
    in vec3 point, normal;
    in vec2 uv;
    centroid out vec3 vPoint, vNormal;
    out vec2 vuv;
    uniform mat4 modelview, persp;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;
        vuv = uv;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";

// One-sided Phong shading from several coloured local lights: white diffuse modulating the texel (or
// light grey), plus each light's highlight in its own colour.
const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 vPoint, vNormal;
    in vec2 vuv;
    out vec4 pColor;
    uniform sampler2D textureImage;
    uniform int nLights = 3;
    uniform vec3 lightPos[3];                  // eye space
    uniform vec3 lightColor[3];
    uniform bool useTexture = true, highlights = true;
    uniform float a = .25, kd = .35, ks = 1, k = 30;
    void main() {
        vec3 N = normalize(vNormal);
        vec3 E = normalize(vPoint);            // eye to point
        float d = 0;
        vec3 s = vec3(0);
        for (int i = 0; i < nLights; i++) {
            vec3 L = normalize(lightPos[i] - vPoint);
            float nl = dot(N, L);
            if (nl <= 0) continue;             // one-sided: this light is behind the surface
            d += kd * nl;
            vec3 R = reflect(L, N);
            s += ks * pow(max(0, dot(R, E)), k) * lightColor[i];
        }
        vec3 color = useTexture ? texture(textureImage, vuv).rgb : vec3(.8);
        vec3 c = min(a + d, 1) * color + (highlights ? s : vec3(0));
        pColor = vec4(clamp(c, 0, 1), 1);
    }
)";

// The lights: eye-space positions beside the cube, in view, placed so that each one's mirror reflection
// in the front face (z = 1, turned toward the lower left) falls at a different spot of it; and colours.
const vec3 lightPositions[3] = {{-1.5f, -.3f, -6.7f}, {-1, -.4f, -6.1f}, {-1.1f, -1.2f, -6.8f}};
const vec3 lightColors[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// A faceted cube vertex with its texture coordinates.
struct Vertex {
    vec3 point, normal;
    vec2 uv;
};

// Where a corner lies on its face's image: the two coordinates across the face, oriented so that seen
// from outside the image is upright on the side faces (v along y) and u runs left to right.
vec2 FaceUv(const cube::Vertex &v) {
    vec3 p = v.point, n = v.normal;
    vec2 st = std::fabs(n.z) > .5f   ? vec2(n.z * p.x, p.y)    // front and back
              : std::fabs(n.x) > .5f ? vec2(-n.x * p.z, p.y)   // right and left
                                     : vec2(p.x, -n.y * p.z);  // top and bottom
    return (st + vec2(1, 1)) * .5f;
}

class TexturedCube : public Demo {
public:
    // Builds the program, the 24 textured vertices and the photo texture on unit 0.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::string why;
        photo = LoadTexture(FindAsset("textures/chelsea.png"), 0, true, &why);
        if (!why.empty()) status = why;  // the default checkerboard is shown instead
        std::vector<Vertex> vertices;
        for (const cube::Vertex &v : cube::FacetedVertices())
            vertices.push_back({v.point, v.normal, FaceUv(v)});
        std::vector<int3> triangles = cube::FacetedTriangles();
        vao.Create();
        vertexBuffer.Create(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(Vertex));
        indexBuffer.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, sizeof(Vertex), offsetof(Vertex, point));
        VertexAttribPointer(program, "normal", 3, sizeof(Vertex), offsetof(Vertex, normal));
        VertexAttribPointer(program, "uv", 2, sizeof(Vertex), offsetof(Vertex, uv));
        glBindVertexArray(0);
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // The shaded cube, then the lights as disks (eye-space points, so drawn with persp alone).
    void Display(double) override {
        glClearColor(.18f, .2f, .24f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, photo);
        SetUniform(program, "textureImage", 0);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        SetUniform3v(program, "lightPos", 3, &lightPositions[0].x);
        SetUniform3v(program, "lightColor", 3, &lightColors[0].x);
        SetUniform(program, "useTexture", !VariantIs("highlights"));
        SetUniform(program, "highlights", !VariantIs("texture"));
        vao.Bind();
        glDrawElements(GL_TRIANGLES, 3 * 2 * cube::nFaces, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.persp, Width(), Height());
        for (int i = 0; i < 3; i++) Disk(lightPositions[i], 12, lightColors[i]);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }

private:
    Program program;
    VertexArray vao;
    Buffer vertexBuffer, indexBuffer;
    Texture photo;
    // Turned to show three faces, 8 units away.
    Camera camera{1, 1, vec3(15, -25, 0), vec3(0, 0, -8), 30};
};

ABINITIO_DEMO(TexturedCube,
              {.id = "textured-cube",
               .chapter = 12,
               .section = "12.4",
               .title = "A textured cube with coloured highlights from three lights",
               .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly",
               .variants = {
                   {"highlights", "figure 12-8 left: coloured highlights on a white cube, no texture"},
                   {"texture", "figure 12-8 middle: texture and diffuse light, no highlights"}}});

}  // namespace
