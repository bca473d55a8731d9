// Bezier: de Casteljau against the Bernstein form, derivatives against finite differences,
// curvature of a circular arc, the Frenet frame and its fallback, subdivision, arc length,
// and C2 joining of two curves after any control point is dragged (sec. 16.1-16.6).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "abinitio/Bezier.h"

namespace abinitio {
namespace {

// Largest coordinate difference.
float Diff(vec3 a, vec3 b) {
    return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}

Bezier RandomCurve(std::mt19937 &rng) {
    std::uniform_real_distribution<float> u(-2, 2);
    Bezier c;
    for (vec3 &q : c.p) q = vec3(u(rng), u(rng), u(rng));
    return c;
}

// The cubic that approximates an arc of radius r about the origin from angle 0 to angle a (radians):
// inner points on the end tangents at 4/3 tan(a/4) r (0.5523 r for a quarter circle).
Bezier Arc(float r, float a) {
    float k = 4.f / 3.f * std::tan(a / 4) * r;
    vec3 e(r * std::cos(a), r * std::sin(a), 0), te(-std::sin(a), std::cos(a), 0);
    return Bezier(vec3(r, 0, 0), vec3(r, k, 0), e - k * te, e);
}
Bezier QuarterCircle(float r) { return Arc(r, 3.14159265f / 2); }

TEST(Bezier, InterpolatesItsEndPoints) {
    Bezier c(vec3(1, 2, 3), vec3(-4, 5, 0), vec3(7, -1, 2), vec3(0, 9, -3));
    EXPECT_LT(Diff(c.Point(0), c.p[0]), 1e-6f);
    EXPECT_LT(Diff(c.Point(1), c.p[3]), 1e-6f);
}

TEST(Bezier, DeCasteljauMatchesBernsteinForm) {
    std::mt19937 rng(7);
    for (int i = 0; i < 50; i++) {
        Bezier c = RandomCurve(rng);
        for (float t = 0; t <= 1; t += .05f) {
            float x = 1 - t;
            vec3 bernstein =
                x * x * x * c.p[0] + 3 * t * x * x * c.p[1] + 3 * t * t * x * c.p[2] + t * t * t * c.p[3];
            EXPECT_LT(Diff(c.Point(t), bernstein), 1e-5f);
            EXPECT_LT(Diff(c.PolynomialPoint(t), bernstein), 1e-5f);
        }
    }
}

TEST(Bezier, EndVelocitiesAreThreeTimesTheEndSegments) {
    Bezier c(vec3(0, 0, 0), vec3(1, 2, 0), vec3(3, 2, 1), vec3(4, 0, 0));
    EXPECT_LT(Diff(c.Velocity(0), 3 * (c.p[1] - c.p[0])), 1e-5f);
    EXPECT_LT(Diff(c.Velocity(1), 3 * (c.p[3] - c.p[2])), 1e-5f);
}

TEST(Bezier, DerivativesMatchFiniteDifferences) {
    std::mt19937 rng(11);
    const double h = 1e-3;
    for (int i = 0; i < 20; i++) {
        Bezier c = RandomCurve(rng);
        for (float t = .1f; t < .95f; t += .1f) {
            vec3 dv = (c.Point(t + float(h)) - c.Point(t - float(h))) / float(2 * h);
            EXPECT_LT(Diff(c.Velocity(t), dv), 2e-2f) << "t " << t;
            vec3 da = (c.Velocity(t + float(h)) - c.Velocity(t - float(h))) / float(2 * h);
            EXPECT_LT(Diff(c.Acceleration(t), da), 2e-2f) << "t " << t;
        }
    }
}

TEST(Bezier, CurvatureOfACircularArcIsOneOverRadius) {
    for (float r : {.5f, 1.f, 4.f}) {
        Bezier c = Arc(r, 3.14159265f / 4);  // a 45 degree arc: the cubic is within 0.3% of 1/r
        for (float t = 0; t <= 1; t += .125f) {
            EXPECT_NEAR(c.CurvatureMagnitude(t), 1 / r, .005f / r) << "r " << r << " t " << t;
            vec3 k = c.Curvature(t);
            EXPECT_NEAR(length(k), 1 / r, .005f / r);
            // it points toward the centre (the origin)
            EXPECT_GT(dot(normalize(k), normalize(-c.Point(t))), .999f);
        }
    }
}

TEST(Bezier, StraightCurveHasNoCurvature) {
    Bezier c(vec3(0, 0, 0), vec3(1, 1, 0), vec3(2, 2, 0), vec3(3, 3, 0));
    EXPECT_LT(length(c.Curvature(.3f)), 1e-5f);
    CurveFrame f = c.Frenet(.3f);
    EXPECT_TRUE(f.degenerate);
    EXPECT_NEAR(length(f.normal), 1, 1e-5f);
    EXPECT_NEAR(dot(f.normal, f.tangent), 0, 1e-5f);
}

TEST(Bezier, FrenetFrameIsOrthonormalAndRightHanded) {
    std::mt19937 rng(3);
    for (int i = 0; i < 20; i++) {
        Bezier c = RandomCurve(rng);
        for (float t = 0; t <= 1; t += .25f) {
            CurveFrame f = c.Frenet(t);
            EXPECT_NEAR(length(f.tangent), 1, 1e-4f);
            EXPECT_NEAR(length(f.normal), 1, 1e-4f);
            EXPECT_NEAR(dot(f.tangent, f.normal), 0, 1e-4f);
            EXPECT_LT(Diff(cross(f.tangent, f.normal), f.binormal), 1e-4f);
            EXPECT_GT(dot(f.tangent, c.Velocity(t)), 0);
            if (!f.degenerate) {
                EXPECT_GT(dot(f.normal, c.Curvature(t)), 0) << "normal toward the centre of curvature";
                EXPECT_GT(dot(f.binormal, cross(c.Velocity(t), c.Acceleration(t))), 0);
            }
            // Frame maps the axes and the origin as sec. 17.4 has it
            mat4 m = c.Frame(t);
            EXPECT_LT(Diff(Vec3(m * vec4(0, 0, 0, 1)), c.Point(t)), 1e-5f);
            EXPECT_LT(Diff(Vec3(m * vec4(1, 0, 0, 0)), f.tangent), 1e-5f);
            EXPECT_LT(Diff(Vec3(m * vec4(0, 1, 0, 0)), f.normal), 1e-5f);
        }
    }
}

TEST(Bezier, FrenetNormalFlipsAtAnInflectionButTheUprightFrameDoesNot) {
    // an S in the z = 0 plane: it inflects at t = .5
    Bezier s(vec3(-2, 0, 0), vec3(-1, 2, 0), vec3(1, -2, 0), vec3(2, 0, 0));
    EXPECT_LT(length(s.Curvature(.5f)), 1e-4f);
    EXPECT_LT(dot(s.Frenet(.2f).normal, s.Frenet(.8f).normal), -.5f) << "the Frenet normal changes sides";
    vec3 up(0, 0, 1);
    for (float t = 0; t <= 1; t += .05f) {
        mat4 m = s.UprightFrame(t, up);
        vec3 y = Vec3(m * vec4(0, 1, 0, 0)), x = Vec3(m * vec4(1, 0, 0, 0));
        EXPECT_NEAR(cross(x, y).z, 1, 1e-4f) << "y is always to the left of the tangent, t " << t;
    }
}

TEST(Bezier, SubdivisionHalvesReproduceTheCurve) {
    std::mt19937 rng(5);
    for (int i = 0; i < 20; i++) {
        Bezier c = RandomCurve(rng), a, b;
        for (float split : {.5f, .3f}) {
            c.Subdivide(split, a, b);
            EXPECT_LT(Diff(a.p[3], b.p[0]), 1e-6f);
            for (float t = 0; t <= 1; t += .1f) {
                EXPECT_LT(Diff(a.Point(t), c.Point(split * t)), 1e-5f);
                EXPECT_LT(Diff(b.Point(t), c.Point(split + (1 - split) * t)), 1e-5f);
            }
        }
        Bezier copy = c;
        copy.Subdivide(.5f, copy, b);  // in place
        EXPECT_LT(Diff(copy.Point(1), c.Point(.5f)), 1e-5f);
        EXPECT_LT(Diff(b.Point(1), c.p[3]), 1e-5f);
    }
}

TEST(Bezier, PolylineHasNPlusOnePointsOnTheCurve) {
    Bezier c = QuarterCircle(1);
    std::vector<vec3> pts;
    c.Polyline(10, pts);
    ASSERT_EQ(pts.size(), 11u);
    EXPECT_LT(Diff(pts[0], c.p[0]), 1e-6f);
    EXPECT_LT(Diff(pts[10], c.p[3]), 1e-6f);
    EXPECT_LT(Diff(pts[4], c.Point(.4f)), 1e-6f);
}

TEST(Bezier, ArcLengthAndItsInverse) {
    Bezier c = QuarterCircle(2);
    EXPECT_NEAR(c.ArcLength(), 3.14159f, .005f);  // a quarter of 2 pi r
    Bezier line(vec3(0, 0, 0), vec3(1, 0, 0), vec3(2, 0, 0), vec3(3, 0, 0));
    EXPECT_NEAR(line.ArcLength(), 3, 1e-4f);
    for (float s : {0.f, .5f, 1.3f, 2.f, 3.f}) {
        float t = c.ParameterAtLength(s);
        EXPECT_NEAR(c.ArcLength(0, t), s, .01f) << "s " << s;
    }
    EXPECT_EQ(c.ParameterAtLength(-1), 0);
    EXPECT_EQ(c.ParameterAtLength(100), 1);
    // not arc-length parameterized: unequal spacing of control points gives t != s / length
    Bezier uneven(vec3(0, 0, 0), vec3(.1f, 0, 0), vec3(.2f, 0, 0), vec3(3, 0, 0));
    EXPECT_GT(std::fabs(uneven.ParameterAtLength(1.5f) - .5f), .05f);
}

// Position, velocity and acceleration agree at the joint.
void ExpectC2(const Bezier &a, const Bezier &b, const char *what) {
    EXPECT_LT(Diff(a.Point(1), b.Point(0)), 1e-5f) << what;
    EXPECT_LT(Diff(a.Velocity(1), b.Velocity(0)), 1e-4f) << what;
    EXPECT_LT(Diff(a.Acceleration(1), b.Acceleration(0)), 1e-4f) << what;
}

TEST(Bezier, JoinC2KeepsTheJointSmoothWhicheverPointIsDragged) {
    Bezier a(vec3(-3, 0, 0), vec3(-2, 1, 0), vec3(-1, 1, 0), vec3(0, 0, 0));
    Bezier b(vec3(0, 0, 0), vec3(1, -1, 0), vec3(2, -1, 0), vec3(3, 0, 0));
    ASSERT_TRUE(JoinC2(a, b, 1));  // make it C2 to begin with
    ExpectC2(a, b, "initial");
    vec3 drag(.3f, -.7f, .4f);
    for (int k = 0; k <= 6; k++) {
        vec3 &q = k <= 3 ? a.p[k] : b.p[k - 3];
        vec3 before = q;
        q += drag;
        ASSERT_TRUE(JoinC2(a, b, k));
        EXPECT_LT(Diff(k <= 3 ? a.p[k] : b.p[k - 3], before + drag), 1e-6f) << "the dragged point stays";
        ExpectC2(a, b, ("after dragging point " + std::to_string(k)).c_str());
    }
    EXPECT_FALSE(JoinC2(a, b, 7));
}

TEST(Bezier, WithoutJoiningADragBreaksC2) {
    // the test above could not pass by accident: a plain drag does break the joint
    Bezier a(vec3(-3, 0, 0), vec3(-2, 1, 0), vec3(-1, 1, 0), vec3(0, 0, 0));
    Bezier b(vec3(0, 0, 0), vec3(1, -1, 0), vec3(2, -1, 0), vec3(3, 0, 0));
    JoinC2(a, b, 1);
    a.p[2] += vec3(0, .5f, 0);
    EXPECT_GT(Diff(a.Velocity(1), b.Velocity(0)), .1f);
}

}  // namespace
}  // namespace abinitio
