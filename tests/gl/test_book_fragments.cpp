// The book's own code fragments, as printed (types, names and argument orders), compile against
// the library after `using namespace abinitio;` and do what the text says.
#include <gtest/gtest.h>

#include <cmath>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "abinitio/GLObjects.h"
#include "abinitio/MeshBasics.h"

using namespace abinitio;

namespace {

// Sec. 2.3 and 4.3: shaders as raw strings, LinkProgramViaCode, a buffer, VertexAttribPointer by name.
TEST(BookFragments, ClearScreenAndColorfulTriangle) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    const char *vertexShader = R"(
        #version 410 core
        in vec2 point;
        in vec3 color;
        out vec4 vColor;
        void main() {
            gl_Position = vec4(point, 0, 1);
            vColor = vec4(color, 1);
        }
    )";
    const char *pixelShader = R"(
        #version 410 core
        in vec4 vColor;
        out vec4 pColor;
        void main() { pColor = vColor; }
    )";
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    vec2 points[] = {{-.45f, -.45f}, {.1f, .45f}, {.75f, 0}};
    vec3 colors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    GLuint vao = 0, vBuffer = 0;
    glGenVertexArrays(1, &vao);  // core profile: the book's code plus a VAO
    glBindVertexArray(vao);
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    int sPnts = sizeof(points), sCols = sizeof(colors);
    glBufferData(GL_ARRAY_BUFFER, sPnts + sCols, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sPnts, points);
    glBufferSubData(GL_ARRAY_BUFFER, sPnts, sCols, colors);
    EXPECT_GE(VertexAttribPointer(program, "point", 2, 0, (void *)0), 0);
    EXPECT_GE(VertexAttribPointer(program, "color", 3, 0, (void *)sizeof(points)), 0);
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteBuffers(1, &vBuffer);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

// Sec. 6.3-6.6: matrices compose right to left and transform column vectors.
TEST(BookFragments, TransformationsComposeAsTheBookSays) {
    vec4 p(1, 0, 0, 1);
    vec4 xp = Translate(-1, -1, 0) * RotateZ(90) * p;  // rotate first, then translate
    EXPECT_NEAR(xp.x, -1, 1e-5);
    EXPECT_NEAR(xp.y, 0, 1e-5);
    vec4 yp = RotateZ(90) * Translate(-1, -1, 0) * p;  // translate first, then rotate
    EXPECT_NEAR(yp.x, 1, 1e-5);
    EXPECT_NEAR(yp.y, 0, 1e-5);
    vec2 rotNew(30, 15);
    vec3 tranNew(0, 0, -5);
    mat4 m = Translate(tranNew) * RotateY(rotNew.x) * RotateX(rotNew.y);
    EXPECT_FLOAT_EQ(m[2][3], -5);  // m[i][3] is the translation
    float cubeSize = .05f, cubeStretch = cubeSize, fieldOfView = 30, aspectRatio = 2;
    float nearDist = .001f, farDist = 500;
    mat4 persp = Perspective(fieldOfView, aspectRatio, nearDist, farDist);
    mat4 scale = Scale(cubeSize, cubeSize, cubeStretch);
    mat4 modelview = Translate(tranNew) * RotateY(rotNew.x) * RotateX(rotNew.y) * scale;
    mat4 view = persp * modelview;
    vec4 c = view * vec4(0, 0, 0, 1);
    EXPECT_NEAR(c.x / c.w, 0, 1e-5);  // the cube's centre projects to the middle of the screen
    EXPECT_NEAR(c.y / c.w, 0, 1e-5);
}

// Sec. 8.3: the book's camera declaration and its matrices.
TEST(BookFragments, CameraDeclaration) {
    int winWidth = 500, winHeight = 500;
    Camera camera(winWidth / 2, winHeight, vec3(0, 0, 0), vec3(0, 0, -1), 30);
    float cubeSize = .05f, cubeStretch = cubeSize;
    mat4 m = camera.fullview * Scale(cubeSize, cubeSize, cubeStretch);
    vec4 centre = m * vec4(0, 0, 0, 1);
    EXPECT_NEAR(centre.x / centre.w, 0, 1e-5);
    EXPECT_NEAR(camera.modelview[2][3], -1, 1e-5);
    camera.MouseDown(125, 250);  // the middle of the camera's 250x500 screen
    camera.MouseDrag(165, 250);
    camera.MouseUp();
    EXPECT_LT(camera.modelview[0][0], .99f) << "a horizontal drag across the arcball should turn the view";
}

// Sec. 10.2: the vertex-normal loop over triangles, and SetVertexNormals giving the same result.
TEST(BookFragments, VertexNormalsByAveraging) {
    vec3 points[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}};
    int triangles[][3] = {{0, 1, 2}, {0, 2, 3}};
    int npoints = 4, ntriangles = 2;
    vec3 normals[4];
    for (int i = 0; i < ntriangles; i++) {
        int *t = triangles[i];
        vec3 p1(points[t[0]]), p2(points[t[1]]), p3(points[t[2]]);
        vec3 n = normalize(cross(p2 - p1, p3 - p2));
        for (int k = 0; k < 3; k++) normals[t[k]] += n;
    }
    for (int i = 0; i < npoints; i++) normals[i] = normalize(normals[i]);
    std::vector<vec3> pts(points, points + 4), lib;
    std::vector<int3> tris = {int3(0, 1, 2), int3(0, 2, 3)};
    SetVertexNormals(pts, tris, lib);
    EXPECT_NEAR(dot(lib[1], normals[1]), 1, 1e-5);  // vertex 1 touches one triangle: same normal
    EXPECT_GT(normals[0].z, 0) << "counter-clockwise triangles face the viewer (+z)";
}

// Sec. 12.5: the texture transform, and sending it as the book does.
TEST(BookFragments, TextureTransformUniform) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    const char *v =
        "#version 410 core\nin vec2 uv;\nuniform mat4 textureTransform = mat4(1);\nout vec2 vUv;\n"
        "void main() { vUv = (textureTransform*vec4(uv, 0, 1)).xy; gl_Position = vec4(uv, 0, 1); }\n";
    const char *p =
        "#version 410 core\nin vec2 vUv;\nout vec4 pColor;\nvoid main() { pColor = vec4(vUv, 0, 1); }\n";
    Program program(LinkProgramViaCode(&v, &p));
    ASSERT_TRUE(program);
    float dx = .1f, dy = .2f, s = 2;
    mat4 t = Translate(dx, dy, 0) * Scale(s);
    EXPECT_TRUE(SetUniform(program, "textureTransform", t));
    vec4 uv = t * vec4(.5f, .5f, 0, 1);
    EXPECT_NEAR(uv.x, 1.1f, 1e-5);
    EXPECT_NEAR(uv.y, 1.2f, 1e-5);
}

}  // namespace
