// Tests of Quaternion.h against glm (the oracle only). glm::quat's constructor order is (w, x, y, z).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

#include "abinitio/Quaternion.h"

using namespace abinitio;

namespace {

constexpr int kTrials = 100;

glm::quat G(const Quaternion &q) { return glm::quat(q.w, q.x, q.y, q.z); }
glm::vec3 G(const vec3 &v) { return {v.x, v.y, v.z}; }

glm::mat3 G(const mat3 &m) {
    glm::mat3 g;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) g[c][r] = m[r][c];
    return g;
}

// Componentwise |a-b| <= tol.
::testing::AssertionResult Near(const Quaternion &a, const glm::quat &b, float tol = 1e-5f) {
    if (std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol && std::fabs(a.z - b.z) <= tol &&
        std::fabs(a.w - b.w) <= tol)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w << ") vs glm (" << b.x << ", " << b.y
           << ", " << b.z << ", " << b.w << ")";
}
::testing::AssertionResult Near(const Quaternion &a, const Quaternion &b, float tol = 1e-5f) {
    return Near(a, G(b), tol);
}

// The same rotation: q and -q both qualify.
::testing::AssertionResult SameRotation(const Quaternion &a, const Quaternion &b, float tol = 1e-5f) {
    return Dot(a, b) >= 0 ? Near(a, b, tol) : Near(a, -b, tol);
}

template <int N, class M>
::testing::AssertionResult NearMat(const M &a, const M &b, float tol) {
    for (int r = 0; r < N; r++)
        for (int c = 0; c < N; c++)
            if (std::fabs(a[r][c] - b[r][c]) > tol)
                return ::testing::AssertionFailure() << "[" << r << "][" << c << "]: " << a << " vs " << b;
    return ::testing::AssertionSuccess();
}
::testing::AssertionResult Near(const mat3 &a, const mat3 &b, float tol = 1e-5f) {
    return NearMat<3>(a, b, tol);
}
::testing::AssertionResult Near(const mat4 &a, const mat4 &b, float tol = 1e-5f) {
    return NearMat<4>(a, b, tol);
}

::testing::AssertionResult Near(const vec3 &a, const glm::vec3 &b, float tol = 1e-5f) {
    if (std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol && std::fabs(a.z - b.z) <= tol)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a << " vs glm (" << b.x << ", " << b.y << ", " << b.z << ")";
}

// Fixed-seed source of random test inputs.
struct Random {
    std::mt19937 rng{7771u};
    float operator()(float lo = -1, float hi = 1) {
        return std::uniform_real_distribution<float>(lo, hi)(rng);
    }
    vec3 Vec3(float lo = -1, float hi = 1) { return {(*this)(lo, hi), (*this)(lo, hi), (*this)(lo, hi)}; }
    vec3 Axis() {
        vec3 a;
        do a = Vec3();
        while (length(a) < .1f);
        return normalize(a);
    }
    Quaternion Rotation() { return Quaternion(Axis(), Radians((*this)(-180, 180))); }
};

// Which of Shepperd's four branches a rotation matrix selects: 0 = w, 1 = x, 2 = y, 3 = z.
int Branch(const mat3 &m) {
    float t = m[0][0] + m[1][1] + m[2][2];
    if (t >= m[0][0] && t >= m[1][1] && t >= m[2][2]) return 0;
    if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) return 1;
    return m[1][1] >= m[2][2] ? 2 : 3;
}

}  // namespace

TEST(Quaternion, DefaultIsIdentity) {
    Quaternion q;
    EXPECT_EQ(q, Quaternion(0, 0, 0, 1));
    EXPECT_EQ(q.GetMatrix(), mat4());
    EXPECT_EQ(q.Get3x3(), mat3());
    EXPECT_EQ(Frame().GetMatrix(), mat4());
    EXPECT_EQ(Quaternion(vec3(), 1.f), Quaternion());  // zero axis: identity, not NaN
}

TEST(Quaternion, AxisAngleVsGlmAngleAxis) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        vec3 axis = rnd.Axis();
        float radians = rnd(-2 * Pi, 2 * Pi);
        Quaternion q(axis * rnd(.2f, 5), radians);  // the axis is normalized internally
        EXPECT_TRUE(Near(q, glm::angleAxis(radians, G(axis))));
        EXPECT_NEAR(q.Norm(), 1, 1e-5f);
        EXPECT_NEAR(q.Length(), 1, 1e-5f);
    }
}

TEST(Quaternion, MatrixMatchesMatBuilders) {
    EXPECT_TRUE(Near(Quaternion(RotateY(30)).GetMatrix(), RotateY(30)));
    EXPECT_TRUE(Near(Quaternion(vec3(0, 1, 0), Radians(30)).GetMatrix(), RotateY(30)));
    EXPECT_TRUE(Near(Quaternion(vec3(1, 0, 0), Radians(-75)).GetMatrix(), RotateX(-75)));
    EXPECT_TRUE(Near(Quaternion(vec3(0, 0, 1), Radians(120)).GetMatrix(), RotateZ(120)));
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        vec3 axis = rnd.Axis();
        float deg = rnd(-360, 360);
        Quaternion q(axis, Radians(deg));
        EXPECT_TRUE(Near(q.GetMatrix(), RotateAxis(axis, deg)));
        // And glm agrees on the rotation matrix (glm is column-major).
        EXPECT_TRUE(
            Near(q.Get3x3(),
                 mat3(glm::mat3_cast(G(q))[0][0], glm::mat3_cast(G(q))[1][0], glm::mat3_cast(G(q))[2][0],
                      glm::mat3_cast(G(q))[0][1], glm::mat3_cast(G(q))[1][1], glm::mat3_cast(G(q))[2][1],
                      glm::mat3_cast(G(q))[0][2], glm::mat3_cast(G(q))[1][2], glm::mat3_cast(G(q))[2][2])));
        vec3 v = rnd.Vec3();
        EXPECT_TRUE(Near(q.RotateVector(v), G(q) * G(v)));
        EXPECT_TRUE(Near(q.RotateVector(v), G(Vec3(q.GetMatrix() * vec4(v, 0)))));
    }
}

TEST(Quaternion, MatrixRoundTripHitsAllFourBranches) {
    Random rnd;
    std::vector<mat4> rotations = {mat4(),
                                   RotateX(180),
                                   RotateY(180),
                                   RotateZ(180),
                                   RotateX(179.9f),
                                   RotateY(-179.5f),
                                   RotateZ(179),
                                   RotateAxis(vec3(1, .1f, .1f), 178),
                                   RotateAxis(vec3(.1f, 1, .2f), 181),
                                   RotateAxis(vec3(.1f, -.2f, 1), -177),
                                   RotateX(.01f),
                                   RotateAxis(vec3(1, 2, 3), 1e-3f)};
    for (int n = 0; n < kTrials; n++) rotations.push_back(RotateAxis(rnd.Axis(), rnd(-180, 180)));
    int hits[4] = {};
    for (const mat4 &r : rotations) {
        mat3 m(r);
        hits[Branch(m)]++;
        Quaternion q(m);
        EXPECT_NEAR(q.Norm(), 1, 1e-5f);
        EXPECT_TRUE(Near(q.Get3x3(), m)) << "branch " << Branch(m);
        EXPECT_TRUE(Near(Quaternion(r).GetMatrix(), r));
        EXPECT_TRUE(SameRotation(q,
                                 Quaternion(glm::quat_cast(G(m)).x, glm::quat_cast(G(m)).y,
                                            glm::quat_cast(G(m)).z, glm::quat_cast(G(m)).w),
                                 1e-4f));
    }
    for (int b = 0; b < 4; b++) EXPECT_GE(hits[b], 2) << "branch " << b << " not exercised";
    // Quaternion -> matrix -> quaternion gives the same rotation back.
    for (int n = 0; n < kTrials; n++) {
        Quaternion q = rnd.Rotation();
        EXPECT_TRUE(SameRotation(Quaternion(q.Get3x3()), q, 1e-4f));
    }
}

TEST(Quaternion, FromScaledMat4DividesOutScale) {
    mat4 r = RotateAxis(vec3(1, -2, .5f), 65);
    mat4 m = Translate(4, 5, 6) * r * Scale(3);
    EXPECT_TRUE(Near(Quaternion(m).GetMatrix(), r));
    // SetMatrix puts scale*rotation back and keeps the translation (the book's RotateTransform).
    mat4 out = Translate(4, 5, 6);
    Quaternion(m).SetMatrix(out, 3);
    EXPECT_TRUE(Near(out, m, 1e-4f));
}

TEST(Quaternion, ProductVsGlmAndMatrixOrder) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        Quaternion a = rnd.Rotation(), b = rnd.Rotation();
        EXPECT_TRUE(Near(a * b, G(a) * G(b)));
        // q1*q2 applies q2 first, like the matrix product.
        EXPECT_TRUE(Near((a * b).GetMatrix(), a.GetMatrix() * b.GetMatrix()));
        EXPECT_TRUE(Near(a * a.Conjugate(), Quaternion()));
        EXPECT_TRUE(Near(a.Conjugate(), glm::conjugate(G(a))));
    }
    // Non-commutative: the order matters.
    Quaternion x(vec3(1, 0, 0), Pi / 2), y(vec3(0, 1, 0), Pi / 2);
    EXPECT_FALSE(Near(x * y, y * x));
}

TEST(Quaternion, NormalizeAndNorm) {
    Quaternion q(1, 2, 3, 4);
    EXPECT_FLOAT_EQ(q.Norm(), 30);  // squared, as in the book
    EXPECT_FLOAT_EQ(q.Length(), std::sqrt(30.f));
    q.Normalize();
    EXPECT_TRUE(Near(q, glm::normalize(glm::quat(4, 1, 2, 3))));
    Quaternion zero(0, 0, 0, 0);
    EXPECT_EQ(zero.Normalize(), Quaternion());
    EXPECT_TRUE(Near(2.f * Quaternion(1, 2, 3, 4), Quaternion(2, 4, 6, 8), 0));
}

TEST(Quaternion, SlerpVsGlmSameHemisphere) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        Quaternion a = rnd.Rotation(), b = rnd.Rotation();
        if (Dot(a, b) < 0) b = -b;
        float t = rnd(0, 1);
        EXPECT_TRUE(Near(Slerp(a, b, t), glm::slerp(G(a), G(b), t), 1e-4f));
        EXPECT_NEAR(Slerp(a, b, t).Norm(), 1, 1e-4f);
    }
    // Nearly parallel inputs take the lerp branch and still agree.
    Quaternion a(vec3(0, 0, 1), .3f), b(vec3(0, 0, 1), .301f);
    EXPECT_TRUE(Near(Slerp(a, b, .5f), glm::slerp(G(a), G(b), .5f), 1e-5f));
    EXPECT_TRUE(Near(Slerp(a, a, .7f), a));
}

TEST(Quaternion, SlerpTakesShorterArc) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        Quaternion a = rnd.Rotation(), b = rnd.Rotation();
        if (Dot(a, b) < 0) b = -b;
        Quaternion negated = -b;  // the same rotation as b, in the far hemisphere
        float t = rnd(0, 1);
        EXPECT_TRUE(Near(Slerp(a, negated, t), Slerp(a, b, t), 1e-5f));
        // Halfway along the short arc is half the (short) angle from a.
        float full = std::acos(std::fmin(1.f, Dot(a, b)));
        float half = std::acos(std::fmin(1.f, std::fabs(Dot(a, Slerp(a, negated, .5f)))));
        EXPECT_NEAR(half, full / 2, 2e-3f);
    }
    // A concrete case: 10 to 350 degrees about z goes through 0, not 180.
    Quaternion q10(vec3(0, 0, 1), Radians(10)), q350(vec3(0, 0, 1), Radians(350));
    EXPECT_TRUE(Near(Slerp(q10, q350, .5f).GetMatrix(), mat4(), 1e-5f));
}

TEST(Quaternion, SlerpEndpoints) {
    Random rnd;
    for (int n = 0; n < kTrials; n++) {
        Quaternion a = rnd.Rotation(), b = rnd.Rotation();
        EXPECT_TRUE(Near(Slerp(a, b, 0), a));
        EXPECT_TRUE(SameRotation(Slerp(a, b, 1), b));  // may come back as -b, the same rotation
        EXPECT_TRUE(Near(Slerp(a, b, 1).GetMatrix(), b.GetMatrix()));
        Quaternion member;
        member.Slerp(a, b, .3f);  // the book's form
        EXPECT_EQ(member, Slerp(a, b, .3f));
    }
}

TEST(Quaternion, FrameMatrixAndInterpolation) {
    Quaternion qa(vec3(0, 1, 0), Radians(20)), qb(vec3(1, 1, 0), Radians(100));
    Frame a(vec3(1, 2, 3), 2, qa), b(vec3(-3, 0, 5), 4, qb);
    EXPECT_TRUE(Near(a.GetMatrix(), Translate(1, 2, 3) * Scale(2) * RotateY(20)));
    EXPECT_TRUE(Near(Interpolate(a, b, 0).GetMatrix(), a.GetMatrix(), 1e-5f));
    EXPECT_TRUE(Near(Interpolate(a, b, 1).GetMatrix(), b.GetMatrix(), 1e-4f));
    Frame mid = Interpolate(a, b, .5f);
    EXPECT_EQ(mid.position, vec3(-1, 1, 4));
    EXPECT_FLOAT_EQ(mid.scale, 3);
    EXPECT_TRUE(Near(mid.orientation, Slerp(qa, qb, .5f)));
    // Rebuilding a frame from its matrix (the book's MatrixOrigin, MatrixScale, Quaternion) round-trips.
    mat4 m = a.GetMatrix();
    Frame back(MatrixOrigin(m), MatrixScale(m), Quaternion(m));
    EXPECT_TRUE(Near(back.GetMatrix(), m, 1e-5f));
}
