// Tests of VecMat.h against glm (the oracle only; the library never uses glm).
// glm is column-major: glm m[c][r] is our m[r][c].
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "abinitio/VecMat.h"

using namespace abinitio;

namespace {

constexpr int kTrials = 100;

glm::vec3 G(const vec3 &v) { return {v.x, v.y, v.z}; }
glm::vec4 G(const vec4 &v) { return {v.x, v.y, v.z, v.w}; }

glm::mat3 G(const mat3 &m) {
    glm::mat3 g;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) g[c][r] = m[r][c];
    return g;
}

glm::mat4 G(const mat4 &m) {
    glm::mat4 g;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) g[c][r] = m[r][c];
    return g;
}

// True when |a-b| <= tol*max(1,|b|): absolute near zero, relative for large entries.
bool Close(float a, float b, float tol) { return std::fabs(a - b) <= tol * std::fmax(1.f, std::fabs(b)); }

template <int N, class Ours, class Glm>
::testing::AssertionResult NearVec(const Ours &a, const Glm &g, float tol) {
    for (int i = 0; i < N; i++)
        if (!Close(a[i], g[i], tol))
            return ::testing::AssertionFailure() << "component " << i << ": " << a[i] << " vs " << g[i];
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult Near(const vec3 &a, const glm::vec3 &g, float tol = 1e-5f) {
    return NearVec<3>(a, g, tol);
}
::testing::AssertionResult Near(const vec4 &a, const glm::vec4 &g, float tol = 1e-5f) {
    return NearVec<4>(a, g, tol);
}
::testing::AssertionResult Near(const vec3 &a, const vec3 &b, float tol = 1e-5f) {
    return NearVec<3>(a, b, tol);
}
::testing::AssertionResult Near(const vec4 &a, const vec4 &b, float tol = 1e-5f) {
    return NearVec<4>(a, b, tol);
}

template <int N, class Ours, class Glm>
::testing::AssertionResult NearMat(const Ours &m, const Glm &g, float tol) {
    for (int r = 0; r < N; r++)
        for (int c = 0; c < N; c++)
            if (!Close(m[r][c], g[c][r], tol))
                return ::testing::AssertionFailure() << "m[" << r << "][" << c << "] = " << m[r][c]
                                                     << " vs glm " << g[c][r] << "\nours " << m;
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult Near(const mat3 &m, const glm::mat3 &g, float tol = 1e-5f) {
    return NearMat<3>(m, g, tol);
}
::testing::AssertionResult Near(const mat4 &m, const glm::mat4 &g, float tol = 1e-5f) {
    return NearMat<4>(m, g, tol);
}
::testing::AssertionResult Near(const mat3 &a, const mat3 &b, float tol = 1e-5f) {
    return NearMat<3>(a, G(b), tol);
}
::testing::AssertionResult Near(const mat4 &a, const mat4 &b, float tol = 1e-5f) {
    return NearMat<4>(a, G(b), tol);
}

bool AllFinite(const float *f, int n) {
    for (int i = 0; i < n; i++)
        if (!std::isfinite(f[i])) return false;
    return true;
}

// Fixed-seed source of random test inputs.
struct Random {
    std::mt19937 rng{20240611u};
    float operator()(float lo = -1, float hi = 1) {
        return std::uniform_real_distribution<float>(lo, hi)(rng);
    }
    vec3 Vec3(float lo = -1, float hi = 1) { return {(*this)(lo, hi), (*this)(lo, hi), (*this)(lo, hi)}; }
    vec4 Vec4(float lo = -1, float hi = 1) {
        return {(*this)(lo, hi), (*this)(lo, hi), (*this)(lo, hi), (*this)(lo, hi)};
    }
    mat3 Mat3() { return {Vec3(), Vec3(), Vec3()}; }
    mat4 Mat4() { return {Vec4(), Vec4(), Vec4(), Vec4()}; }
    // A unit-length axis, away from zero so normalizing is well conditioned.
    vec3 Axis() {
        vec3 a;
        do a = Vec3();
        while (length(a) < .1f);
        return a;
    }
};

}  // namespace

TEST(VecMat, VectorLayoutAndConstructors) {
    static_assert(sizeof(vec2) == 2 * sizeof(float) && sizeof(vec3) == 3 * sizeof(float) &&
                      sizeof(vec4) == 4 * sizeof(float),
                  "vectors must be tightly packed floats");
    static_assert(sizeof(mat3) == 9 * sizeof(float) && sizeof(mat4) == 16 * sizeof(float), "packed matrices");
    EXPECT_EQ(vec3(), vec3(0, 0, 0));
    EXPECT_EQ(vec4(), vec4(0, 0, 0, 0));
    EXPECT_EQ(vec3(2.5f), vec3(2.5f, 2.5f, 2.5f));
    EXPECT_EQ(vec4(-1.f), vec4(-1, -1, -1, -1));
    EXPECT_EQ(vec2(3.f), vec2(3, 3));
    const float f[] = {1, 2, 3, 4};
    EXPECT_EQ(vec2(f), vec2(1, 2));
    EXPECT_EQ(vec3(f), vec3(1, 2, 3));
    EXPECT_EQ(vec4(f), vec4(1, 2, 3, 4));
    EXPECT_EQ(vec3(vec2(1, 2)), vec3(1, 2, 0));
    EXPECT_EQ(vec3(vec2(1, 2), 5), vec3(1, 2, 5));
    EXPECT_EQ(vec4(vec3(1, 2, 3)), vec4(1, 2, 3, 1));
    EXPECT_EQ(vec4(vec3(1, 2, 3), 0), vec4(1, 2, 3, 0));
    EXPECT_EQ(vec4(vec2(1, 2)), vec4(1, 2, 0, 1));
    EXPECT_EQ(vec4(vec2(1, 2), 7, 8), vec4(1, 2, 7, 8));
    vec4 v(1, 2, 3, 4);
    std::size_t k = 3;
    v[2] = 9;
    EXPECT_EQ(v[k], 4);  // a size_t index must not be ambiguous with the float* conversion
    EXPECT_EQ(v.z, 9);
    float *p = v;
    const vec4 &cv = v;
    const float *cp = cv;
    EXPECT_EQ(p, &v.x);
    EXPECT_EQ(cp[1], 2);
    EXPECT_EQ(cv[3], 4);
    EXPECT_NE(vec3(1, 2, 3), vec3(1, 2, 4));
}

TEST(VecMat, VectorArithmeticVsGlm) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        vec4 a = rnd.Vec4(), b = rnd.Vec4(.5f, 2);
        float s = rnd(.5f, 2);
        glm::vec4 ga = G(a), gb = G(b);
        EXPECT_TRUE(Near(-a, -ga));
        EXPECT_TRUE(Near(a + b, ga + gb));
        EXPECT_TRUE(Near(a - b, ga - gb));
        EXPECT_TRUE(Near(a * s, ga * s));
        EXPECT_TRUE(Near(s * a, s * ga));
        EXPECT_TRUE(Near(a / s, ga / s));
        EXPECT_TRUE(Near(a * b, ga * gb));
        EXPECT_TRUE(Near(a / b, ga / gb));
        EXPECT_NEAR(dot(a, b), glm::dot(ga, gb), 1e-5f);
        EXPECT_NEAR(length(a), glm::length(ga), 1e-5f);
        EXPECT_TRUE(Near(normalize(a), glm::normalize(ga)));
        vec4 c = a;
        c += b, c *= s, c -= a, c /= b, c *= b, c /= s;
        EXPECT_TRUE(Near(c, ((ga + gb) * s - ga) / gb * gb / s));

        vec3 u = Vec3(a), w = Vec3(b);
        glm::vec3 gu = G(u), gw = G(w);
        EXPECT_TRUE(Near(cross(u, w), glm::cross(gu, gw)));
        EXPECT_TRUE(Near(u * w, gu * gw));
        EXPECT_TRUE(Near(u / w, gu / gw));
        EXPECT_TRUE(Near(normalize(u), glm::normalize(gu)));
        EXPECT_NEAR(dot(u, w), glm::dot(gu, gw), 1e-5f);
        EXPECT_NEAR(length(u), glm::length(gu), 1e-5f);
        EXPECT_TRUE(Near(lerp(u, w, s), glm::mix(gu, gw, s)));

        vec2 p(a.x, a.y), q(b.x, b.y);
        EXPECT_NEAR(cross(p, q), cross(vec3(p), vec3(q)).z, 1e-6f);
        EXPECT_NEAR(length(p), glm::length(glm::vec2(a.x, a.y)), 1e-6f);
    }
}

TEST(VecMat, Vec4ComponentProductUsesW) {
    // The original header computed w*v.z here.
    EXPECT_EQ(vec4(1, 2, 3, 4) * vec4(5, 6, 7, 8), vec4(5, 12, 21, 32));
    vec4 v(1, 2, 3, 4);
    v *= vec4(5, 6, 7, 8);
    EXPECT_EQ(v.w, 32);
    EXPECT_EQ(vec4(5, 12, 21, 32) / vec4(5, 6, 7, 8), vec4(1, 2, 3, 4));
}

TEST(VecMat, NormalizeZeroGivesZeroNotNaN) {
    EXPECT_EQ(normalize(vec2()), vec2());
    EXPECT_EQ(normalize(vec3()), vec3());
    EXPECT_EQ(normalize(vec4()), vec4());
    EXPECT_TRUE(Near(normalize(vec3(0, 3, 4)), vec3(0, .6f, .8f)));
    vec3 tiny = normalize(vec3(1e-20f, 0, 0));
    EXPECT_TRUE(AllFinite(tiny, 3));
}

TEST(VecMat, CrossIsRightHanded) {
    EXPECT_EQ(cross(vec3(1, 0, 0), vec3(0, 1, 0)), vec3(0, 0, 1));
    EXPECT_EQ(cross(vec3(0, 1, 0), vec3(0, 0, 1)), vec3(1, 0, 0));
    EXPECT_GT(cross(vec2(1, 0), vec2(0, 1)), 0);  // b counter-clockwise from a
    EXPECT_EQ(cross(vec2(2, 3), vec2(5, 7)), 2 * 7 - 3 * 5);
}

TEST(VecMat, IntTuples) {
    int3 t(1, 2, 3);
    t[1] = 5;
    EXPECT_EQ(t, int3(1, 5, 3));
    EXPECT_EQ(t + int3(1, 1, 1), int3(2, 6, 4));
    EXPECT_EQ(t - int3(1, 1, 1), int3(0, 4, 2));
    EXPECT_EQ(int2(4, 5)[1], 5);
    EXPECT_EQ(int2(4, 5) + int2(1, 2), int2(5, 7));
    EXPECT_NE(int4(1, 2, 3, 4), int4(1, 2, 3, 5));
    EXPECT_EQ(int4(1, 2, 3, 4)[3], 4);
    EXPECT_EQ(int4(), int4(0, 0, 0, 0));
}

TEST(VecMat, MatrixLayoutIsRowMajorWithColumnVectors) {
    mat4 id;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) EXPECT_EQ(id[i][j], i == j ? 1.f : 0.f);
    EXPECT_EQ(mat4(2.f)[3][3], 2);
    mat4 m(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const float *f = m;
    for (int k = 0; k < 16; k++) EXPECT_EQ(f[k], k);
    EXPECT_EQ(m[1][2], 6);  // row 1, column 2
    EXPECT_EQ(m[2], vec4(8, 9, 10, 11));
    mat4 t = Translate(5, 6, 7);
    EXPECT_EQ(t[0][3], 5);
    EXPECT_EQ(t[1][3], 6);
    EXPECT_EQ(t[2][3], 7);
    EXPECT_EQ(t * vec4(1, 1, 1, 1), vec4(6, 7, 8, 1));
    EXPECT_EQ(t * vec4(1, 1, 1, 0), vec4(1, 1, 1, 0));  // directions ignore translation
    mat4 rows(vec4(1, 2, 3, 4), vec4(5, 6, 7, 8), vec4(9, 10, 11, 12));
    EXPECT_EQ(rows[3], vec4(0, 0, 0, 1));
    mat3 m3(1, 2, 3, 4, 5, 6, 7, 8, 9);
    EXPECT_EQ(m3[2][0], 7);
    EXPECT_EQ(((const float *)m3)[5], 6);
    mat4 up(m3);
    EXPECT_EQ(up[1], vec4(4, 5, 6, 0));
    EXPECT_EQ(up[3], vec4(0, 0, 0, 1));
    EXPECT_EQ(mat3(m), mat3(0, 1, 2, 4, 5, 6, 8, 9, 10));
    EXPECT_EQ(mat3(), mat3(1, 0, 0, 0, 1, 0, 0, 0, 1));
    EXPECT_NE(mat4(), mat4(2.f));
}

TEST(VecMat, MatrixProductsVsGlm) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        mat4 a = rnd.Mat4(), b = rnd.Mat4();
        vec4 v = rnd.Vec4();
        float s = rnd();
        EXPECT_TRUE(Near(a * b, G(a) * G(b)));
        EXPECT_TRUE(Near(a * v, G(a) * G(v)));
        EXPECT_TRUE(Near(a * s, G(a) * s));
        EXPECT_TRUE(Near(s * a, s * G(a)));
        EXPECT_TRUE(Near((a * b) * v, a * (b * v)));
        mat4 c = a;
        c *= b;
        EXPECT_EQ(c, a * b);
        mat3 p = rnd.Mat3(), q = rnd.Mat3();
        vec3 u = Vec3(v);
        EXPECT_TRUE(Near(p * q, G(p) * G(q)));
        EXPECT_TRUE(Near(p * u, G(p) * G(u)));
        EXPECT_TRUE(Near(p * s, G(p) * s));
    }
}

TEST(VecMat, TransposeDeterminantInverseVsGlm) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        mat4 m = rnd.Mat4();
        mat3 m3 = rnd.Mat3();
        EXPECT_TRUE(Near(Transpose(m), glm::transpose(G(m))));
        EXPECT_TRUE(Near(Transpose(m3), glm::transpose(G(m3))));
        EXPECT_NEAR(Determinant(m), glm::determinant(G(m)), 1e-5f);
        EXPECT_NEAR(Determinant(m3), glm::determinant(G(m3)), 1e-5f);
        // Random matrices can be badly conditioned; scale the tolerance by the inverse's size.
        float d4 = std::fabs(Determinant(m)), d3 = std::fabs(Determinant(m3));
        if (d4 > 1e-3f) {
            EXPECT_TRUE(Near(Inverse(m), glm::inverse(G(m)), 1e-5f / d4));
            EXPECT_TRUE(Near(Inverse(m) * m, mat4(), 1e-5f / d4));
            EXPECT_TRUE(Near(m * Inverse(m), mat4(), 1e-5f / d4));
        }
        if (d3 > 1e-3f) {
            EXPECT_TRUE(Near(Inverse(m3), glm::inverse(G(m3)), 1e-5f / d3));
            EXPECT_TRUE(Near(Inverse(m3) * m3, mat3(), 1e-5f / d3));
        }
        float out[16];
        EXPECT_TRUE(InvertMatrix4x4(m, out));
        EXPECT_TRUE(Near(mat4(out[0], out[1], out[2], out[3], out[4], out[5], out[6], out[7], out[8], out[9],
                              out[10], out[11], out[12], out[13], out[14], out[15]),
                         Inverse(m), 0));
    }
    // Inverting in place (out aliases in) works.
    mat4 m = Translate(1, 2, 3) * RotateY(30) * Scale(2);
    mat4 copy = m;
    ASSERT_TRUE(InvertMatrix4x4(m, m));
    EXPECT_TRUE(Near(m * copy, mat4()));
    // Transforms invert exactly as expected.
    EXPECT_TRUE(Near(Inverse(Translate(1, 2, 3)), Translate(-1, -2, -3)));
    EXPECT_TRUE(Near(Inverse(RotateZ(40)), RotateZ(-40)));
    EXPECT_TRUE(Near(Inverse(Scale(.001f)), Scale(1000), 1e-5f));  // small scales are not "singular"
}

TEST(VecMat, SingularInverseIsIdentityNotNaN) {
    const float nan = std::nanf("");
    mat4 singular4[] = {mat4(0.f), Scale(1, 0, 1),
                        mat4(1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12),      // two equal rows
                        mat4(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16),  // rank 2
                        mat4(nan)};
    for (const mat4 &m : singular4) {
        float out[16] = {};
        EXPECT_FALSE(InvertMatrix4x4(m, out)) << m;
        mat4 inv = Inverse(m);
        EXPECT_TRUE(AllFinite(inv, 16)) << inv;
        EXPECT_EQ(inv, mat4());
    }
    mat3 singular3[] = {mat3(0.f), mat3(1, 2, 3, 2, 4, 6, 0, 0, 1), mat3(1, 2, 3, 4, 5, 6, 7, 8, 9)};
    for (const mat3 &m : singular3) {
        float out[9];
        EXPECT_FALSE(InvertMatrix3x3(m, out)) << m;
        EXPECT_EQ(Inverse(m), mat3());
    }
    EXPECT_TRUE(AllFinite(NormalMatrix(Scale(0)), 9));
}

TEST(VecMat, BuildersVsGlm) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        vec3 v = rnd.Vec3(-5, 5), axis = rnd.Axis();
        float deg = rnd(-360, 360), s = rnd(.1f, 3);
        glm::mat4 I(1);
        EXPECT_TRUE(Near(Scale(s), glm::scale(I, glm::vec3(s))));
        EXPECT_TRUE(Near(Scale(v.x, v.y, v.z), glm::scale(I, G(v))));
        EXPECT_TRUE(Near(Scale(v), glm::scale(I, G(v))));
        EXPECT_TRUE(Near(Translate(v.x, v.y, v.z), glm::translate(I, G(v))));
        EXPECT_TRUE(Near(Translate(v), glm::translate(I, G(v))));
        EXPECT_TRUE(Near(RotateX(deg), glm::rotate(I, glm::radians(deg), glm::vec3(1, 0, 0))));
        EXPECT_TRUE(Near(RotateY(deg), glm::rotate(I, glm::radians(deg), glm::vec3(0, 1, 0))));
        EXPECT_TRUE(Near(RotateZ(deg), glm::rotate(I, glm::radians(deg), glm::vec3(0, 0, 1))));
        vec3 unnormalized = axis * rnd(.2f, 5);
        EXPECT_TRUE(
            Near(RotateAxis(unnormalized, deg), glm::rotate(I, glm::radians(deg), glm::normalize(G(axis)))));
        EXPECT_EQ(Rotate(unnormalized, deg), RotateAxis(unnormalized, deg));

        float fov = rnd(10, 150), aspect = rnd(.3f, 3), nearD = rnd(.01f, 1), farD = nearD + rnd(1, 100);
        EXPECT_TRUE(Near(Perspective(fov, aspect, nearD, farD),
                         glm::perspective(glm::radians(fov), aspect, nearD, farD), 1e-4f));
        float l = rnd(-3, -.1f), r = rnd(.1f, 3), b = rnd(-3, -.1f), t = rnd(.1f, 3);
        EXPECT_TRUE(Near(Frustum(l, r, b, t, nearD, farD), glm::frustum(l, r, b, t, nearD, farD), 1e-4f));
        EXPECT_TRUE(
            Near(Orthographic(l, r, b, t, -nearD, farD), glm::ortho(l, r, b, t, -nearD, farD), 1e-4f));
        EXPECT_TRUE(Near(Orthographic(l, r, b, t), glm::ortho(l, r, b, t, -1.f, 1.f), 1e-4f));

        vec3 eye = rnd.Vec3(-10, 10), target = eye + rnd.Axis() * rnd(1, 10), up = rnd.Axis();
        EXPECT_TRUE(Near(LookAt(eye, target, up), glm::lookAt(G(eye), G(target), G(up)), 1e-4f));
        EXPECT_TRUE(Near(LookTowards(eye, target - eye, up), glm::lookAt(G(eye), G(target), G(up)), 1e-4f));
    }
    // A zero axis gives identity, not NaN.
    EXPECT_EQ(RotateAxis(vec3(), 30), mat4());
}

TEST(VecMat, RotationsAreCounterClockwise) {
    EXPECT_TRUE(Near(RotateZ(90) * vec4(1, 0, 0, 1), vec4(0, 1, 0, 1)));
    EXPECT_TRUE(Near(RotateX(90) * vec4(0, 1, 0, 1), vec4(0, 0, 1, 1)));
    EXPECT_TRUE(Near(RotateY(90) * vec4(0, 0, 1, 1), vec4(1, 0, 0, 1)));
    EXPECT_TRUE(Near(RotateAxis(vec3(1, 1, 1), 120) * vec4(1, 0, 0, 1), vec4(0, 1, 0, 1)));
    // The book's m = Translate*RotateZ*RotateY applies RotateY first.
    mat4 m = Translate(1, 2, 3) * RotateZ(30) * RotateY(15);
    vec4 p(1, 1, 1, 1);
    EXPECT_TRUE(Near(m * p, Translate(1, 2, 3) * (RotateZ(30) * (RotateY(15) * p))));
}

TEST(VecMat, LookAtSendsEyeToOriginLookingDownMinusZ) {
    vec3 eye(3, 4, 5), target(1, -2, 0);
    mat4 v = LookAt(eye, target, vec3(0, 1, 0));
    EXPECT_TRUE(Near(v * vec4(eye, 1), vec4(0, 0, 0, 1)));
    vec4 t = v * vec4(target, 1);
    EXPECT_NEAR(t.x, 0, 1e-5f);
    EXPECT_NEAR(t.y, 0, 1e-5f);
    EXPECT_NEAR(t.z, -length(target - eye), 1e-5f);
}

TEST(VecMat, PerspectiveMapsNearAndFarToClipCube) {
    mat4 p = Perspective(60, 1.5f, 2, 50);
    vec4 n = p * vec4(0, 0, -2, 1), f = p * vec4(0, 0, -50, 1);
    EXPECT_NEAR(n.z / n.w, -1, 1e-5f);
    EXPECT_NEAR(f.z / f.w, 1, 1e-5f);
    float top = 2 * std::tan(Radians(30));  // top of the view at the near plane
    vec4 e = p * vec4(1.5f * top, top, -2, 1);
    EXPECT_NEAR(e.x / e.w, 1, 1e-5f);
    EXPECT_NEAR(e.y / e.w, 1, 1e-5f);
}

TEST(VecMat, ViewportMapsNdcToPixelsAndDepthToUnit) {
    mat4 vp = Viewport(10, 20, 640, 480);
    EXPECT_TRUE(Near(vp * vec4(-1, -1, -1, 1), vec4(10, 20, 0, 1)));
    EXPECT_TRUE(Near(vp * vec4(1, 1, 1, 1), vec4(650, 500, 1, 1)));
    EXPECT_TRUE(Near(vp * vec4(0, 0, 0, 1), vec4(330, 260, .5f, 1)));
    // Viewport after the perspective divide agrees with glm::project (GL depth range [0,1]).
    Random rnd;
    mat4 proj = Perspective(50, 640.f / 480, .5f, 20), model = Translate(0, 0, -5) * RotateY(20);
    glm::vec4 glmViewport(10, 20, 640, 480);
    for (int n = 0; n < kTrials; n++) {
        vec3 obj = rnd.Vec3(-2, 2);
        vec4 clip = proj * model * vec4(obj, 1);
        vec4 win = vp * vec4(Vec3(clip) / clip.w, 1);
        EXPECT_TRUE(Near(Vec3(win), glm::project(G(obj), G(model), G(proj), glmViewport), 1e-4f));
    }
}

TEST(VecMat, NormalMatrixVsGlm) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        mat4 m = Translate(rnd.Vec3()) * RotateAxis(rnd.Axis(), rnd(-180, 180)) * Scale(rnd.Vec3(.2f, 3));
        EXPECT_TRUE(Near(NormalMatrix(m), glm::inverseTranspose(glm::mat3(G(m))), 1e-4f));
        // A transformed normal stays perpendicular to a transformed tangent under non-uniform scale.
        vec3 normal = rnd.Axis(), tangent = normalize(cross(normal, rnd.Axis()));
        vec3 nt = NormalMatrix(m) * normal, tt = mat3(m) * tangent;
        EXPECT_NEAR(dot(normalize(nt), normalize(tt)), 0, 1e-4f);
    }
}

TEST(VecMat, OriginScaleAndReferenceFrame) {
    mat4 m = Translate(1, 2, 3) * RotateAxis(vec3(1, 2, 3), 70) * Scale(2.5f);
    EXPECT_TRUE(Near(MatrixOrigin(m), vec3(1, 2, 3)));
    EXPECT_NEAR(MatrixScale(m), 2.5f, 1e-5f);
    SetMatrixOrigin(m, vec3(-4, 5, 6));
    EXPECT_EQ(MatrixOrigin(m), vec3(-4, 5, 6));
    EXPECT_EQ(m[3], vec4(0, 0, 0, 1));
    vec3 x(0, 1, 0), y(-1, 0, 0), z(0, 0, 1), o(7, 8, 9);
    mat4 f = ReferenceFrame(x, y, z, o);
    EXPECT_EQ(f * vec4(1, 0, 0, 0), vec4(x, 0));
    EXPECT_EQ(f * vec4(0, 1, 0, 0), vec4(y, 0));
    EXPECT_EQ(f * vec4(0, 0, 1, 0), vec4(z, 0));
    EXPECT_EQ(f * vec4(0, 0, 0, 1), vec4(o, 1));
}

TEST(VecMat, RadiansAndDegrees) {
    EXPECT_FLOAT_EQ(Radians(180), Pi);
    EXPECT_FLOAT_EQ(Degrees(Pi / 2), 90);
    EXPECT_FLOAT_EQ(Radians(45), glm::radians(45.f));
    EXPECT_NEAR(Pi, std::acos(-1.0), 1e-6);
}

TEST(VecMat, BookFragmentsCompileAndAgree) {
    // Section 21.5 interpolates f1[3] and f2[3], meaning the translations; with m[i][j] = row i, column j
    // (which the same fragment's m[i][3] = p[i] relies on) the translation is column 3, i.e. Transpose(f)[3].
    mat4 f1 = Translate(2, 0, 0), f2 = Translate(4, 2, 0);
    float t = .25f;
    vec4 p = (1 - t) * Transpose(f1)[3] + t * Transpose(f2)[3];
    EXPECT_TRUE(Near(p, vec4(2.5f, .5f, 0, 1)));
    mat4 m;
    for (int i = 0; i < 3; i++) m[i][3] = p[i];
    EXPECT_TRUE(Near(MatrixOrigin(m), vec3(2.5f, .5f, 0)));
    // Bump mapping: points and uvs as matrix columns.
    vec3 p1(1, 0, 0), p2(0, 1, 0), p3(0, 0, 1);
    vec2 t1(0, 0), t2(1, 0), t3(0, 1);
    mat3 P = Transpose(mat3(p1, p2, p3));
    mat3 T = Transpose(mat3(vec3(t1, 1), vec3(t2, 1), vec3(t3, 1)));
    EXPECT_EQ(P * vec3(0, 1, 0), p2);
    EXPECT_EQ(T * vec3(0, 0, 1), vec3(t3, 1));
    // Arcball: dot of a vec2 difference.
    vec2 dif = vec2(3, 4) - vec2(0, 0);
    EXPECT_TRUE(dot(dif, dif) < 26);
    mat4 view = Perspective(30, 1, .1f, 10) * Translate(vec3(0, 0, -5)) * RotateY(10) * RotateX(20);
    EXPECT_TRUE(AllFinite(view, 16));
}
