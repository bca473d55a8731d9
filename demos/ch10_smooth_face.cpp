// ch10_smooth_face.cpp — Exercise: A Smooth-Shaded Face (book section 10.2, with sec 10.1's lighting)
// A digitized half face (demos/data/face.txt) reflected about its mid-line x = 0 into a full face, the
// mid-line vertices shared by both halves so no crease runs down the middle. Vertex normals are the
// average of the surrounding triangle normals; the rasterizer interpolates them and the pixel shader
// evaluates Phong lighting I = a + d(L.N) + s(R.E)^k (Phong shading) for a local light given in eye
// space, two-sided, in a skin colour. The Camera starts with a slight 3/4 turn so the relief reads.
// The creases variant splits the upper-lip line and the nose sides (SplitCreases) before the
// normals are computed, so they shade sharply.
// Keys and variants: see the registration below.
#include <iterator>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Embedded.h"
#include "abinitio/GLObjects.h"
#include "abinitio/MeshBasics.h"
#include "kit/SmoothFaceScene.h"

using namespace abinitio;

namespace {

// Transforms point and normal into eye space for the pixel shader (sec 10.2 "Changes to the Vertex Shader").
const char *vertexShader = R"(
    #version 410 core
    in vec3 point, normal;
    out vec3 vPoint, vNormal;
    uniform mat4 modelview, persp;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";

// Phong lighting per pixel with the reflected light vector R (sec 10.1), C = a Ca + d Cd + s Cs.
const char *pixelShader = R"(
    #version 410 core
    in vec3 vPoint, vNormal;
    out vec4 pColor;
    uniform vec3 lightPos;                  // local light, eye space
    uniform vec3 color;                     // diffuse (skin) colour
    uniform vec3 specularColor = vec3(1);   // the light's colour
    uniform float a = .2, kd = .85, ks = .4, k = 60;
    void main() {
        vec3 N = normalize(vNormal);        // interpolated normals are not unit length
        vec3 L = normalize(lightPos - vPoint);
        vec3 E = normalize(vPoint);         // eye (at the origin) to point, as the book has it
        vec3 R = reflect(L, N);             // reflect() flips L too, so R.E > 0 at the highlight
        float d = kd * abs(dot(N, L));      // two-sided: the back of the mask is lit too
        float s = ks * pow(max(0, dot(R, E)), k);
        pColor = vec4(clamp(a * color + d * color + s * specularColor, 0, 1), 1);
    }
)";

// Light positions (eye space; the face is centred 5 units down -z) that L cycles through: upper left,
// upper right, below; all in front of the face.
const vec3 lights[] = {{-3, 2, -2}, {2.5f, 1.5f, -1.5f}, {0, -2, -1}};

// Mirrors the half face WITH every mid-line vertex duplicated (what the bonus warns against), so the
// two halves share no vertex and their normals disagree along the mid-line (figure 10-10).
void ReflectDuplicatingMidline(std::vector<vec3> &points, std::vector<int3> &triangles) {
    int n = int(points.size()), nTriangles = int(triangles.size());
    for (int i = 0; i < n; i++) points.push_back(vec3(-points[i].x, points[i].y, points[i].z));
    for (int i = 0; i < nTriangles; i++) {
        int3 t = triangles[i];
        triangles.push_back(int3(t.i1 + n, t.i3 + n, t.i2 + n));  // reversed: reflection flips the winding
    }
}

class SmoothFace : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::string why;
        return BuildMesh(why) || Fail(why);
    }
    // Each variant builds its own mesh from the same half face.
    void VariantChanged() override {
        std::string why;
        status = BuildMesh(why) ? "" : why;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(.18f, .2f, .24f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "lightPos", lights[light]);
        SetUniform(program, "color", vec3(.92f, .68f, .55f));
        vao.Bind();
        glDrawElements(GL_TRIANGLES, GLsizei(3 * nTriangles), GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'L') light = (light + 1) % int(std::size(lights));
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices, elements;
    size_t nTriangles = 0;
    int light = 0;
    Camera camera = kit::smooth_face_scene::StartCamera();

    // Reads the half face, reflects it, sizes it, creases it (variant) and uploads points + normals.
    // On failure, why says what is wrong with the data.
    bool BuildMesh(std::string &why) {
        const char *text = EmbeddedText("face.txt");
        if (!text) {
            why = "face.txt is not embedded in this build";
            return false;
        }
        std::vector<vec3> points, normals;
        std::vector<int3> triangles;
        std::vector<int2> creases;
        if (!ReadFaceData(text, points, triangles, creases, &why)) {
            why = "face.txt " + why;  // ReadFaceData says which line and what is wrong
            return false;
        }
        if (VariantIs("duplicated-midline"))
            ReflectDuplicatingMidline(points, triangles);
        else
            ReflectHalf(points, triangles, 0, 1e-3f, &creases);  // also mirrors the crease edges
        SetUnitSize(points);
        if (VariantIs("creases")) SplitCreases(points, triangles, creases);
        SetVertexNormals(points, triangles, normals);
        // One buffer: all points, then all normals (sec 10.2 "Changes to InitVertexBuffer").
        size_t sizePts = points.size() * sizeof(vec3);
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, nullptr, 2 * sizePts);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sizePts), points.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sizePts), GLsizeiptr(sizePts), normals.data());
        elements.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "normal", 3, 0, sizePts);
        glBindVertexArray(0);
        nTriangles = triangles.size();
        return true;
    }
};

ABINITIO_DEMO(SmoothFace,
              {.id = "smooth-face",
               .chapter = 10,
               .section = "10.2",
               .title = "A smooth-shaded face: Phong lighting and Phong shading",
               .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly; L: move the light",
               .variants = {
                   {"creases", "challenging bonus: sharp creases along the upper lip and nose sides"},
                   {"duplicated-midline",
                    "figure 10-10: mid-line vertices duplicated by the reflection leave a crease"}}});

}  // namespace
