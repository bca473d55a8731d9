// Chapter 6 (matrices): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
// Sections: 6.3 "Vector and Matrix Types" and "Concatenations", 6.4 transformation order, 6.5
// matrix use in the vertex shader (SetUniform of a mat4), 6.6 RotateLetter3D (mouse variables,
// Display's view, bonus 1's translation), 6.6 "Ups and Downs" (GL_VIEWPORT into a vec4), 6.7
// "Staying Centered" (vec3 = mat4*vec4).
#include <gtest/gtest.h>

#include "BookGL.h"
#include "GLXtras.h"
#include "VecMat.h"

namespace {

// Sec. 6.3: the builders and transforming a promoted point.
TEST(BookCh06, BuildersAndPromotedPoint) {
    float sx = 2, sy = 3, sz = 4, tx = 1, ty = 2, tz = 3;
    vec3 p(1, 1, 1);
    {
        mat4 m = Scale(sx, sy, sz);
        vec4 xp = m * vec4(p, 1);
        EXPECT_EQ(xp, vec4(2, 3, 4, 1));
    }
    {
        mat4 m = Translate(tx, ty, tz);
        vec4 xp = m * vec4(p, 1);
        EXPECT_EQ(xp, vec4(2, 3, 4, 1));
    }
}

// Sec. 6.3 "Concatenations": rotate about Y, then about Z, then translate; m2*m1 applies m1 first.
TEST(BookCh06, ConcatenationsApplyRightToLeft) {
    float dx = 1, dy = 2, dz = 3, x = 0, y = 0, z = 1;
    mat4 m = Translate(dx, dy, dz) * RotateZ(30) * RotateY(15);
    // rotate about Y, then about Z, then translate
    vec4 step = Translate(dx, dy, dz) * (RotateZ(30) * (RotateY(15) * vec4(0, 0, 1, 1)));
    vec4 all = m * vec4(0, 0, 1, 1);
    for (int i = 0; i < 4; i++) EXPECT_NEAR(all[i], step[i], 1e-5f);
    mat4 m1 = RotateZ(90), m2 = Translate(5, 0, 0);
    vec4 p(x, y, z, 1);
    vec4 q = m2 * m1 * p;
    EXPECT_NEAR(q.x, 5, 1e-5f);
    EXPECT_NEAR(q.z, 1, 1e-5f);
    mat4 m21 = m2 * m1;
    vec4 q2 = m21 * p;  // the book's "mat4 m = m2*m1; vec4 q = m*p;"
    EXPECT_EQ(q2, q);
    vec4 r = m2 * m1 * vec4(1, 0, 0, 1);
    EXPECT_NEAR(r.x, 5, 1e-5f);  // (1,0) turned to (0,1), then moved 5 in x
    EXPECT_NEAR(r.y, 1, 1e-5f);
}

// Sec. 6.4: rotate first, then translate; or translate first, then rotate (the printed line
// lacks its ';', mended).
TEST(BookCh06, TranslateAfterRotate) {
    vec4 p(1, 0, 0, 1);             // same as 2D point in XY-plane
    mat4 R = RotateZ(90);           // rotation in XY-plane
    mat4 T = Translate(-1, -1, 0);  // translation in XY-plane
    vec4 xp = Translate(-1, -1, 0) * RotateZ(90) * p;
    EXPECT_NEAR(xp.x, -1, 1e-5);
    EXPECT_NEAR(xp.y, 0, 1e-5);
    vec4 xp2 = RotateZ(90) * Translate(-1, -1, 0) * p;
    EXPECT_NEAR(xp2.x, 1, 1e-5);
    EXPECT_NEAR(xp2.y, 0, 1e-5);
    EXPECT_EQ(T * R * p, xp);
}

// Sec. 6.4 "Effect of Rotation / Rotation Order": the two orders differ.
TEST(BookCh06, RotationOrderMatters) {
    vec4 p(0, 0, 1, 1);
    mat4 R1 = RotateX(90);
    mat4 R2 = RotateY(90);
    vec4 xp1 = R1 * R2 * p;         // rotate about Y-axis, then X
    vec4 xp2 = R2 * R1 * p;         // rotate about X-axis, then Y
    EXPECT_NEAR(xp1.x, 1, 1e-5f);   // Y takes +z to +x; X leaves x alone
    EXPECT_NEAR(xp2.y, -1, 1e-5f);  // X takes +z to -y; Y leaves y alone
}

// Sec. 6.5 and 6.6: a matrix uniform drives the vertex shader: view = Translate(...) moves the
// point drawn at the origin, and RotateY(rotNew.x)*RotateX(rotNew.y) as Display sends it.
TEST(BookCh06, MatrixUniformInTheVertexShader) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    booktest::Target target(64, 64);
    ASSERT_TRUE(target.Complete());
    const char *vertexShader = R"(
        #version 150
        in vec2 point;
        uniform mat4 view;
        void main() {
            gl_Position = view*vec4(point, 0, 1);
        }
    )";
    const char *pixelShader = "#version 150\nout vec4 pColor;\nvoid main() { pColor = vec4(1); }\n";
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    GLuint vao = 0, buffer = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    vec2 square[] = {{-.1f, -.1f}, {.1f, -.1f}, {.1f, .1f}, {-.1f, -.1f}, {.1f, .1f}, {-.1f, .1f}};
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(square), square, GL_STATIC_DRAW);
    glUseProgram(program);
    VertexAttribPointer(program, "point", 2, 0, (void *)0);
    // Sec. 6.5's Display: m = RotateZ(radAng) (degrees, whatever the name says), then a translation.
    float radAng = 90;
    mat4 m = Translate(.5f, 0, 0) * RotateZ(radAng);
    SetUniform(program, "view", m);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(48, 32), 255, 255, 255)) << "moved to x = .5";
    EXPECT_TRUE(booktest::Near(booktest::Pixel(32, 32), 0, 0, 0)) << "not at the centre any more";
    // Sec. 6.6: a mouse drag of (dx, dy) pixels turns the letter by rotSpeed degrees per pixel.
    vec2 mouseDown(0, 0);  // location of last mouse down
    vec2 rotOld(0, 0), rotNew(0, 0);
    float rotSpeed = .3f;  // degree rotation per #pixels dragged by mouse
    double x = 100, y = 40;
    mouseDown = vec2((float)x, (float)y);
    x = 400;  // dragged 300 pixels right
    vec2 dif((float)x - mouseDown.x, (float)y - mouseDown.y);
    rotNew = rotOld + rotSpeed * dif;
    EXPECT_NEAR(rotNew.x, 90, 1e-4f);
    mat4 view = RotateY(rotNew.x) * RotateX(rotNew.y);
    SetUniform(program, "view", view);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(32, 32), 0, 0, 0)) << "turned 90 degrees: seen edge-on";
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteBuffers(1, &buffer);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

// Sec. 6.6 bonus 1: shift-drag translates, with y negated (the cursor's y grows downward). The
// book prints vec2(dif.x, -dif.y, 0), three numbers in a vec2: a misprint for vec3, used here.
TEST(BookCh06, BonusMoveTranslates) {
    vec2 mouseDown(10, 10), rotOld(0, 0), rotNew(0, 0);
    float rotSpeed = .3f;
    vec3 tranOld(0, 0, 0), tranNew(0, 0, 0);
    float tranSpeed = .01f;
    double x = 60, y = 30;
    bool shift = true;
    vec2 mouse((float)x, (float)y), dif = mouse - mouseDown;
    // translate or rotate
    if (shift)
        tranNew = tranOld + tranSpeed * vec3(dif.x, -dif.y, 0);
    else
        rotNew = rotOld + rotSpeed * dif;
    EXPECT_NEAR(tranNew.x, .5f, 1e-5f);
    EXPECT_NEAR(tranNew.y, -.2f, 1e-5f) << "dragging down the screen moves down";
    mat4 m = Translate(tranNew) * RotateY(rotNew.x) * RotateX(rotNew.y);
    EXPECT_NEAR(m[0][3], .5f, 1e-5f);
}

// Sec. 6.6 "Ups and Downs": the viewport read into a vec4, and the cursor's y flipped with it.
TEST(BookCh06, UpsAndDownsViewportHeight) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    glViewport(0, 0, 300, 200);
    float yMouse = 50, y;
    vec4 vp;
    glGetFloatv(GL_VIEWPORT, (float *)&vp);
    float screenHeight = vp[3];
    y = screenHeight - yMouse;
    EXPECT_EQ(y, 150);
}

// Sec. 6.7 "Staying Centered": rotate and scale about a centre c, the result taken as a vec3
// (the OCR lost the angle's name; a here).
TEST(BookCh06, StayingCentered) {
    vec3 c(1, 1, 0), p(2, 1, 0);
    float a = 90;
    vec3 pTransform = Translate(c) * RotateZ(a) * Translate(-c) * vec4(p, 1);
    EXPECT_NEAR(pTransform.x, 1, 1e-5f);
    EXPECT_NEAR(pTransform.y, 2, 1e-5f);
    EXPECT_NEAR(pTransform.z, 0, 1e-5f);
    {
        vec3 s(3, 2, 1);
        vec3 pTransform = Translate(c) * Scale(s) * Translate(-c) * vec4(p, 1);
        EXPECT_EQ(pTransform, vec3(4, 1, 0));  // cx+sx(px-cx) = 1+3*1, cy+sy(py-cy) = 1
    }
    {
        float s = 2;
        vec3 pTransform = Translate(c) * Scale(s) * Translate(-c) * vec4(p, 1);
        EXPECT_EQ(pTransform, vec3(3, 1, 0));
    }
}

}  // namespace
