// Chapter 9 (shading): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
// Sections: 9.2 faceted shading (SetUniform of modelview and persp; "Duplication of Vertices":
// Normalize(Cross(...)), vec3 from a float[3], Vertex(...); VertexAttribPointer with offsets into
// the struct; camera.modelview, camera.persp, lightVec; GL_QUADS, so a compatibility context),
// 9.3 bonus 1 (two programs), 9.4 (view = persp*modelview).
#include <gtest/gtest.h>

#include <vector>

#include "BookGL.h"
#include "Camera.h"
#include "GLXtras.h"
#include "VecMat.h"

namespace {

float l = -1, r = 1, b = -1, t = 1, n = -1, f = 1;  // left, right, bottom, top, near, far
float points[][3] = {{l, b, n}, {l, b, f}, {l, t, n}, {l, t, f}, {r, b, n}, {r, b, f}, {r, t, n}, {r, t, f}};
float colors[][3] = {{0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, 0, 0}, {1, 1, 1}};
int faces[][4] = {{1, 3, 2, 0}, {6, 7, 5, 4}, {4, 5, 1, 0}, {3, 7, 6, 2}, {2, 6, 4, 0}, {5, 7, 3, 1}};

// Sec. 9.2 "Duplication of Vertices" (the reader's struct; the book calls the array both verts and
// vertices, and uses verts.data(): a vector here, vertices naming its storage).
struct Vertex {
    vec3 point, color, normal;
    Vertex() = default;
    // The book's Vertex(p, c, n) is C++20's aggregate initialisation by parentheses, which clang
    // before 16 lacks.
    Vertex(vec3 p, vec3 c, vec3 n) : point(p), color(c), normal(n) {}
};
std::vector<Vertex> verts(24);
Vertex *vertices = verts.data();
GLuint vBuffer = 0;

void InitVertexBuffer() {
    // create vertex array
    int nvrts = sizeof(faces) / sizeof(int), nfaces = nvrts / 4;
    int vsize = sizeof(Vertex);
    for (int i = 0; i < nfaces; i++) {
        int *f = faces[i];
        vec3 p1(points[f[0]]), p2(points[f[1]]), p3(points[f[2]]);
        vec3 n = Normalize(Cross(p3 - p2, p2 - p1));  // use n for 4 face verts
        for (int k = 0; k < 4; k++) {
            int vid = f[k];
            vertices[4 * i + k] = Vertex(vec3(points[vid]), vec3(colors[vid]), n);
        }
    }
    // create and bind GPU vertex buffer, copy vertex data
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    glBufferData(GL_ARRAY_BUFFER, nvrts * vsize, verts.data(), GL_STATIC_DRAW);
}

// Sec. 9.2: every face's normal is a unit axis, and the same for its four vertices.
TEST(BookCh09, FaceNormalsFromNormalizeCross) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);  // InitVertexBuffer ends with the buffer calls
    InitVertexBuffer();
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteBuffers(1, &vBuffer);
    for (int i = 0; i < 6; i++) {
        vec3 nrm = vertices[4 * i].normal;
        EXPECT_NEAR(length(nrm), 1, 1e-6f) << "face " << i;
        EXPECT_NEAR(std::fabs(nrm.x) + std::fabs(nrm.y) + std::fabs(nrm.z), 1, 1e-6f) << "an axis";
        for (int k = 1; k < 4; k++) EXPECT_EQ(vertices[4 * i + k].normal, nrm);
        // Perpendicular to the face: the face's points differ only across it.
        vec3 c = vertices[4 * i].point;
        for (int k = 1; k < 4; k++) EXPECT_NEAR(dot(vertices[4 * i + k].point - c, nrm), 0, 1e-6f);
    }
    EXPECT_EQ(vertices[0].point, vec3(points[1])) << "vec3 from the float[3] row";
    EXPECT_EQ(vertices[0].color, vec3(colors[1]));
}

const char *vertexFacetShader = R"(
    #version 130
    in vec3 point;
    in vec3 color;
    in vec3 normal;        // stored in vertex buffer
    out vec3 vColor;
    uniform mat4 modelview;
    uniform mat4 persp;
    uniform vec3 lightVec = vec3(1,.5,-1);
    void main() {
        // set gl_Position to input point transformed by both matrices:
        gl_Position = persp*modelview*vec4(point, 1);
        // transform normal by modelview, set to unit length:
        vec3 xnormal = normalize((modelview*vec4(normal, 0)).xyz);
        // ensure light vector is unit length:
        vec3 vlight = normalize(lightVec);
        // set ambient, two-sided diffuse, and specular coefficients:
        float a = .1;
        float d = abs(dot(xnormal, vlight));
        float s = pow(d, 50);
        // set intensity and output color:
        float intensity = clamp(a+d+s, 0, 1);
        vColor = intensity*color;
    }
)";
const char *vertexColorfulShader = R"(
    #version 130
    in vec3 point;
    in vec3 color;
    out vec3 vColor;
    uniform mat4 modelview;
    uniform mat4 persp;
    void main() {
        gl_Position = persp*modelview*vec4(point, 1);
        vColor = color;
    }
)";
const char *pixelShader =
    "#version 130\nin vec3 vColor;\nout vec4 pColor;\nvoid main() { pColor = vec4(vColor, 1); }\n";

// Sec. 9.2's Display and 9.3's two programs: the faceted cube's front face, lit straight on, is
// brighter than the same face shaded colourfully with a light at a grazing angle.
TEST(BookCh09, FacetedCubeLitByLightVec) {
    BOOK_GL_OR_SKIP(booktest::Profile::Compatibility);
    booktest::Target target(100, 100);
    ASSERT_TRUE(target.Complete());
    GLuint progColorful = LinkProgramViaCode(&vertexColorfulShader, &pixelShader);
    GLuint progGouraud = LinkProgramViaCode(&vertexFacetShader, &pixelShader);
    ASSERT_NE(progColorful, 0u);
    ASSERT_NE(progGouraud, 0u);
    InitVertexBuffer();
    Camera camera(100, 100, vec3(0, 0, 0), vec3(0, 0, -8));
    glEnable(GL_DEPTH_TEST);
    // Draws the cube with the program; the front face (z = +1) faces the camera.
    auto draw = [&](GLuint program, vec3 lightVec) {
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        VertexAttribPointer(program, "point", 3, sizeof(Vertex), (void *)0);               // no skip
        VertexAttribPointer(program, "color", 3, sizeof(Vertex), (void *)(sizeof(vec3)));  // skip point
        if (program == progGouraud)
            VertexAttribPointer(program, "normal", 3, sizeof(Vertex), (void *)(2 * sizeof(vec3)));
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        if (program == progGouraud) SetUniform(program, "lightVec", lightVec);
        glDrawArrays(GL_QUADS, 0, sizeof(Vertex) * 24 / sizeof(Vertex));
        return booktest::Pixel(50, 50);
    };
    booktest::Rgba colorful = draw(progColorful, vec3()), head = draw(progGouraud, vec3(0, 0, 1)),
                   grazing = draw(progGouraud, vec3(.7f, .4f, -.2f));
    EXPECT_EQ(PrintGLErrors(), 0);
    // The front face's centre: the average of red, yellow, white and green corners (0,1,3,5,7).
    EXPECT_GT(colorful.r + colorful.g + colorful.b, 200) << colorful;
    EXPECT_TRUE(booktest::Near(head, colorful.r, colorful.g, colorful.b, 6)) << "lit head-on: " << head;
    EXPECT_LT(grazing.r + grazing.g + grazing.b, head.r + head.g + head.b - 60) << grazing;
    // Sec. 9.4: without shading, one matrix does.
    mat4 persp = camera.persp, modelview = camera.modelview;
    mat4 view = persp * modelview;
    EXPECT_EQ(view, camera.fullview);
    glDisable(GL_DEPTH_TEST);
    glDeleteBuffers(1, &vBuffer);
    DeleteProgram(progColorful);
    DeleteProgram(progGouraud);
}

}  // namespace
