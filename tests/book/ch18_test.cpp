// Chapter 18 (parametric patches): the book's printed code, through its own headers and without a
// namespace, compiles and does what the text says. The book has the reader write SetCoeffs,
// PointFromCtrlPts, PointFromCoeffs and BezierPatch(s, t, &p, &n) on a global array of control
// points; they compile beside Bezier.h, whose library forms take the control points first (so the
// two are overloads) and agree with them.
//   18.6  vec3 ctrlPt[4][4]; vec3 coeff[4][4]; SetCoeffs() (mat4 m(vec4(-1,3,-3,1), ...), m*g*m);
//         PointFromCtrlPts(s, t) by BezierPoint; PointFromCoeffs(s, t)
//   18.7  ctrlPts[i][j] = vec3(vals[i], vals[j], i%3==0||j%3==0? .5:0); SetVertices(res, init) through
//         glMapBuffer and through a std::vector<Vertex>, each calling BezierPatch(s, t, &p, &n)
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "Bezier.h"
#include "BookCanvas.h"
#include "GLXtras.h"
#include "VecMat.h"

vec3 ctrlPt[4][4];               // 16 Bezier control points, indexed [s][t]
vec3 coeff[4][4];                // 16 polynomial coefficients in x,y,z
vec3 (&ctlPt)[4][4] = ctrlPt;    // the book's PointFromCtrlPts spells it ctlPt,
vec3 (&ctrlPts)[4][4] = ctrlPt;  // and its initialisation ctrlPts

void SetCoeffs() {
    // set Bezier coefficient matrix
    mat4 m(vec4(-1, 3, -3, 1), vec4(3, -6, 3, 0), vec4(-3, 3, 0, 0), vec4(1, 0, 0, 0));
    mat4 g;
    for (int k = 0; k < 3; k++) {  // separately x, y, z (the printed braces are unbalanced)
        for (int i = 0; i < 16; i++) g[i / 4][i % 4] = ctrlPt[i / 4][i % 4][k];  // geometry matrix
        mat4 c = m * g * m;                                                      // coefficient matrix
        for (int i = 0; i < 16; i++) coeff[i / 4][i % 4][k] = c[i / 4][i % 4];   // copy to 3D coeffs
    }
}

vec3 PointFromCtrlPts(float s, float t) {
    vec3 spt[4];
    for (int i = 0; i < 4; i++) spt[i] = BezierPoint(s, ctlPt[i][0], ctlPt[i][1], ctlPt[i][2], ctlPt[i][3]);
    return BezierPoint(t, spt[0], spt[1], spt[2], spt[3]);
}

vec3 PointFromCoeffs(float s, float t) {
    vec3 p;
    float s2 = s * s, s3 = s * s2, t2 = t * t, ta[] = {t * t2, t2, t, 1};
    for (int i = 0; i < 4; i++)
        p += ta[i] * (s3 * coeff[i][0] + s2 * coeff[i][1] + s * coeff[i][2] + coeff[i][3]);
    return p;
}

// The reader's BezierPatch (sec. 18.7: "assumed to be either PointFromCtrlPoints or PointFromCoeffs"),
// with the normal from the two tangents by central differences.
void BezierPatch(float s, float t, vec3 *p, vec3 *n) {
    *p = PointFromCoeffs(s, t);
    float e = 1e-3f;
    vec3 ds = PointFromCoeffs(s + e, t) - PointFromCoeffs(s - e, t);
    vec3 dt = PointFromCoeffs(s, t + e) - PointFromCoeffs(s, t - e);
    *n = normalize(cross(ds, dt));
}

GLuint vBufferId = 0;
int nQuadrilaterals = 0;

void SetVertices(int res, bool init = false) {
    // activate GPU vertex buffer
    glBindBuffer(GL_ARRAY_BUFFER, vBufferId);
    // get pointers to GPU memory for vertices, normals
    nQuadrilaterals = res * res;
    int sizeBuffer = 2 * 4 * nQuadrilaterals * sizeof(vec3);
    if (init) glBufferData(GL_ARRAY_BUFFER, sizeBuffer, NULL, GL_STATIC_DRAW);
    vec3 *vPtr = (vec3 *)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    for (int i = 0; i < res; i++) {
        float s0 = (float)i / res, s1 = (float)(i + 1) / res;
        for (int j = 0; j < res; j++) {
            float t0 = (float)j / res, t1 = (float)(j + 1) / res;
            BezierPatch(s0, t0, vPtr, vPtr + 1);
            vPtr += 2;
            BezierPatch(s1, t0, vPtr, vPtr + 1);
            vPtr += 2;
            BezierPatch(s1, t1, vPtr, vPtr + 1);
            vPtr += 2;
            BezierPatch(s0, t1, vPtr, vPtr + 1);
            vPtr += 2;
        }
    }
    glUnmapBuffer(GL_ARRAY_BUFFER);
}

struct Vertex {
    vec3 point, normal;
};

// The second SetVertices, renamed beside the first; sizeBuffer is declared outside the printed `if`,
// where the final glBufferSubData can see it.
void SetVerticesViaCpu(int res, bool init = false) {
    // activate GPU vertex buffer
    glBindBuffer(GL_ARRAY_BUFFER, vBufferId);
    int nQuadrilaterals = res * res;
    int sizeBuffer = 2 * 4 * nQuadrilaterals * sizeof(vec3);
    if (init) {
        // allocate GPU memory
        glBufferData(GL_ARRAY_BUFFER, sizeBuffer, NULL, GL_STATIC_DRAW);
    }
    // store points in dynamic array
    std::vector<Vertex> vertices(4 * nQuadrilaterals);
    Vertex *v = &vertices[0];
    for (int i = 0; i < res; i++) {
        float s0 = (float)i / res, s1 = (float)(i + 1) / res;
        for (int j = 0; j < res; j++) {
            float t0 = (float)j / res, t1 = (float)(j + 1) / res;
            BezierPatch(s0, t0, &v->point, &v->normal);
            v++;
            BezierPatch(s1, t0, &v->point, &v->normal);
            v++;
            BezierPatch(s1, t1, &v->point, &v->normal);
            v++;
            BezierPatch(s0, t1, &v->point, &v->normal);
            v++;
        }
    }
    // transfer to GPU
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeBuffer, vertices.data());
}

namespace {

// Sec. 18.7's default control points.
void InitControlPoints() {
    float vals[] = {-.75, -.25, .25, .75};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) ctrlPts[i][j] = vec3(vals[i], vals[j], i % 3 == 0 || j % 3 == 0 ? .5 : 0);
}

// Sec. 18.6: the two methods agree, with each other and with the library's forms.
TEST(BookCh18, PointFromCtrlPtsAndCoeffs) {
    InitControlPoints();
    ctrlPt[1][2].z = 1;  // not symmetric, so a mixed-up index would show
    SetCoeffs();
    vec3 libCoeffs[4][4];
    SetCoeffs(ctrlPt, libCoeffs);
    for (float s : {0.f, .2f, .5f, 1.f})
        for (float t : {0.f, .4f, .7f, 1.f}) {
            vec3 a = PointFromCtrlPts(s, t), b = PointFromCoeffs(s, t);
            EXPECT_NEAR(length(a - b), 0, 1e-5) << s << ", " << t;
            EXPECT_NEAR(length(a - PointFromCtrlPts(ctrlPt, s, t)), 0, 1e-5);
            EXPECT_NEAR(length(b - PointFromCoeffs(libCoeffs, s, t)), 0, 1e-5);
        }
    // "The patch interpolates the four corner control points"; s runs with the second index.
    EXPECT_NEAR(length(PointFromCoeffs(0, 0) - ctrlPt[0][0]), 0, 1e-5);
    EXPECT_NEAR(length(PointFromCoeffs(1, 0) - ctrlPt[0][3]), 0, 1e-5);
    EXPECT_NEAR(length(PointFromCoeffs(0, 1) - ctrlPt[3][0]), 0, 1e-5);
    // The library's BezierPatch(ctrlPts, s, t, &p, &n) against the reader's BezierPatch(s, t, &p, &n).
    vec3 p, n, lp, ln;
    BezierPatch(.3f, .6f, &p, &n);
    BezierPatch(ctrlPt, .3f, .6f, &lp, &ln);
    EXPECT_NEAR(length(p - lp), 0, 1e-5);
    EXPECT_NEAR(dot(n, ln), 1, 1e-3);
}

// Sec. 18.7: both SetVertices fill the GPU buffer with the patch's points and normals, four a quad.
TEST(BookCh18, SetVertices) {
    BOOK_CANVAS(canvas, 16, 16);
    InitControlPoints();
    SetCoeffs();
    glGenBuffers(1, &vBufferId);
    int res = 4;
    for (bool viaCpu : {false, true}) {
        if (viaCpu)
            SetVerticesViaCpu(res, true);
        else
            SetVertices(res, true);
        EXPECT_EQ(nQuadrilaterals, res * res);
        std::vector<vec3> data(2 * 4 * res * res);
        glBindBuffer(GL_ARRAY_BUFFER, vBufferId);
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, data.size() * sizeof(vec3), data.data());
        EXPECT_NEAR(length(data[0] - ctrlPt[0][0]), 0, 1e-5) << "quad 0 corner (s0, t0)";
        vec3 p, n;
        BezierPatch(.25f, 0, &p, &n);
        EXPECT_NEAR(length(data[2] - p), 0, 1e-5) << "quad 0 corner (s1, t0)";
        EXPECT_NEAR(length(data[3] - n), 0, 1e-5) << "its normal after it";
        BezierPatch(.5f, .5f, &p, &n);  // quad (1, 1)'s third corner (s1, t1)
        EXPECT_NEAR(length(data[2 * (4 * (1 * res + 1) + 2)] - p), 0, 1e-5)
            << (viaCpu ? "via cpu" : "mapped");
        EXPECT_NEAR(p.z, 7 / 32.f, 1e-5) << "the middle: 9/16 of its weight on the inner points (z = 0)";
        EXPECT_GT(std::abs(n.z), .99f) << "and level there, by symmetry";
    }
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteBuffers(1, &vBufferId);
}

}  // namespace
