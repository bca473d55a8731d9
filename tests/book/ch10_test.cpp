// Chapter 10 (smooth shading): the book's printed library calls, through its own headers and
// without a namespace, compile and do what the text says.
// Sections: 10.2 "Define Vertices" (three ways to write the points), "Scale and Offset the
// Vertices" (SetUnitSize: vec3(FLT_MAX), p[k], .5f*(mn+mx)), "Triangle Orientation" (cross),
// "Compute Surface Normals" (normalize(cross(...)), +=), "Changes to Display" (VertexAttribPointer
// of normals after the points), the bonus's reflected vertex.
#include <float.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "BookGL.h"
#include "GLXtras.h"
#include "Mesh.h"
#include "VecMat.h"

namespace {

// Sec. 10.2: a small "face" (a tent of four triangles around a raised centre), in the book's three
// forms (numbers for its placeholders x0, y0, z0, ...).
vec3 points[] = {vec3(0, 0, 2), vec3(4, 0, 0), vec3(4, 4, 0), vec3(0, 4, 0), vec3(2, 2, 4)};
float pointsAsFloats[][3] = {{0, 0, 2}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
vec3 pointsBraced[] = {{0, 0, 2}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
int triangles[][3] = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};  // counter-clockwise from +z
int ntriangles = 4;

// Sec. 10.2 "Scale and Offset the Vertices", as printed.
void SetUnitSize() {
    int npoints = sizeof(points) / sizeof(vec3);
    // scale and offset so that points all within +/- 1 in x, y, and z
    vec3 mn(FLT_MAX), mx(-FLT_MAX);
    for (int i = 0; i < npoints; i++) {
        vec3 p = points[i];
        for (int k = 0; k < 3; k++) {
            if (p[k] < mn[k]) mn[k] = p[k];
            if (p[k] > mx[k]) mx[k] = p[k];
        }
    }
    vec3 center = .5f * (mn + mx), range = mx - mn;
    float maxXY = range.x > range.y ? range.x : range.y;
    float maxrange = maxXY > range.z ? maxXY : range.z;
    float s = 2 / maxrange;
    for (int i = 0; i < npoints; i++) points[i] = s * (points[i] - center);
}

TEST(BookCh10, PointsThreeWaysAndSetUnitSize) {
    for (int i = 0; i < 4; i++) {
        EXPECT_EQ(vec3(pointsAsFloats[i]), points[i]);
        EXPECT_EQ(pointsBraced[i], points[i]);
    }
    SetUnitSize();
    vec3 mn(FLT_MAX), mx(-FLT_MAX);
    for (vec3 p : points)
        for (int k = 0; k < 3; k++) mn[k] = std::fmin(mn[k], p[k]), mx[k] = std::fmax(mx[k], p[k]);
    EXPECT_EQ(mn, vec3(-1, -1, -1)) << "the largest range (4, in x, y and z) spans -1 to 1";
    EXPECT_EQ(mx, vec3(1, 1, 1));
    EXPECT_EQ(points[4], vec3(0, 0, 1));
}

// Sec. 10.2 "Triangle Orientation": for v1, v2, v3 counter-clockwise, cross(v2-v1, v3-v2) faces
// the viewer.
TEST(BookCh10, CounterClockwiseCrossFacesTheViewer) {
    vec3 v1(0, 0, 0), v2(1, 0, 0), v3(0, 1, 0);
    EXPECT_GT(cross(v2 - v1, v3 - v2).z, 0);
}

// Sec. 10.2 "Compute Surface Normals", as printed. npoints = sizeof(points)/sizeof(int) is three
// times the number of points (the book's slip); the loops still work, the extra normals staying
// zero. The loop computes cross(p3-p2, p2-p1), which for counter-clockwise triangles faces away
// from the viewer, the opposite of the text's cross(v2-v1, v3-v2); a two-sided shader hides which.
TEST(BookCh10, VertexNormalsByAveraging) {
    vec3 points[] = {vec3(-1, -1, 0), vec3(1, -1, 0), vec3(1, 1, 0), vec3(-1, 1, 0), vec3(0, 0, 1)};
    // declare array of normals, one for each point
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wsizeof-array-div"  // the book's slip, kept as printed
    const int npoints = sizeof(points) / sizeof(int);
#pragma GCC diagnostic pop
    vec3 normals[npoints];
    // zero array
    for (int i = 0; i < npoints; i++) normals[i] = vec3(0, 0, 0);
    // compute normal for each triangle, accumulate for each vertex
    for (int i = 0; i < ntriangles; i++) {
        int *t = triangles[i];
        vec3 p1(points[t[0]]), p2(points[t[1]]), p3(points[t[2]]);
        vec3 n = normalize(cross(p3 - p2, p2 - p1));
        for (int k = 0; k < 3; k++) normals[t[k]] += n;
    }
    // set vertex normals to unit length
    for (int i = 0; i < npoints; i++) normals[i] = normalize(normals[i]);
    for (int i = 0; i < 5; i++) EXPECT_NEAR(length(normals[i]), 1, 1e-5f) << i;
    EXPECT_EQ(normals[npoints - 1], vec3(0, 0, 0))
        << "the surplus stays zero (normalize keeps a zero vector)";
    EXPECT_NEAR(normals[4].x, 0, 1e-5f) << "the apex: the four faces' average points straight along z";
    EXPECT_NEAR(normals[4].y, 0, 1e-5f);
    EXPECT_NEAR(normals[4].z, -1, 1e-5f) << "cross(p3-p2, p2-p1): away from the viewer";
    EXPECT_GT(normals[0].x, 0) << "the (-x, -y) corner's normal leans inward (+x, +y) with its faces'";
    EXPECT_GT(normals[0].y, 0);
}

// The library's SetVertexNormals (Mesh.h, ch. 15) averages the same way, facing the viewer.
TEST(BookCh10, SetVertexNormalsAgreesWithTheLoop) {
    std::vector<vec3> pts = {vec3(-1, -1, 0), vec3(1, -1, 0), vec3(1, 1, 0), vec3(-1, 1, 0), vec3(0, 0, 1)},
                      lib;
    std::vector<int3> tris;
    for (auto &t : triangles) tris.push_back(int3(t[0], t[1], t[2]));
    SetVertexNormals(pts, tris, lib);
    ASSERT_EQ(lib.size(), pts.size());
    EXPECT_NEAR(lib[4].z, 1, 1e-5f) << "counter-clockwise triangles face the viewer (+z)";
    EXPECT_LT(lib[0].x, 0) << "outward at the (-x, -y) corner";
}

// Sec. 10.2 "Changes to Display": points then normals, in one buffer, fed by offset.
TEST(BookCh10, PointsAndNormalsFeed) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    const char *vertexShader = R"(
        #version 150
        in vec3 point;
        in vec3 normal;
        out vec3 vNormal;
        void main() { gl_Position = vec4(point.xy, 0, 1); vNormal = normal; }
    )";
    const char *pixelShader = R"(
        #version 150
        in vec3 vNormal;
        out vec4 pColor;
        void main() { pColor = vec4(abs(normalize(vNormal)), 1); }
    )";
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    booktest::Target target(32, 32);
    vec3 points[] = {vec3(-1, -1, 0), vec3(3, -1, 0), vec3(-1, 3, 0)};  // covers the window
    vec3 normals[] = {vec3(0, 0, 1), vec3(0, 0, 1), vec3(0, 0, 1)};
    GLuint vao = 0, vBuffer = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    int sizePts = sizeof(points), sizeNms = sizeof(normals);
    glBufferData(GL_ARRAY_BUFFER, sizePts + sizeNms, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizePts, points);
    glBufferSubData(GL_ARRAY_BUFFER, sizePts, sizeNms, normals);
    glUseProgram(program);
    VertexAttribPointer(program, "point", 3, 0, (void *)0);
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wint-to-pointer-cast"  // an int offset cast as printed
    VertexAttribPointer(program, "normal", 3, 0, (void *)sizePts);
#pragma GCC diagnostic pop
    glDrawArrays(GL_TRIANGLES, 0, 3);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(16, 16), 0, 0, 255)) << booktest::Pixel(16, 16);
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteBuffers(1, &vBuffer);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

// Sec. 10.2 bonus: a vertex reflected about the face's mid-line.
TEST(BookCh10, ReflectedVertex) {
    float midX = 1;
    vec3 oldPoint(.25f, 2, 3);
    vec3 reflected = vec3(2 * midX - oldPoint.x, oldPoint.y, oldPoint.z);
    EXPECT_EQ(reflected, vec3(1.75f, 2, 3));
}

}  // namespace
