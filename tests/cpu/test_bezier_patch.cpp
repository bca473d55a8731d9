// Tests of BezierPatch.h (chapter 18): corners, the two evaluations (control points and C = M B M),
// boundary curves, normals against finite-difference tangents, subdivision, tessellation, the Coons
// patch's interpolation of its boundaries, and the .bpt reader with the Utah teapot.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "abinitio/BezierPatch.h"

namespace abinitio {
namespace {

// A patch of 16 random points in [-2, 2]^3.
BezierPatch RandomPatch(std::mt19937 &rng) {
    std::uniform_real_distribution<float> u(-2, 2);
    BezierPatch b;
    for (auto &row : b.p)
        for (vec3 &q : row) q = vec3(u(rng), u(rng), u(rng));
    return b;
}

// The book's default patch (sec. 18.7): a 4 x 4 grid with the boundary raised.
BezierPatch BookPatch() {
    float vals[] = {-.75f, -.25f, .25f, .75f};
    BezierPatch b;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) b.p[i][j] = vec3(vals[i], vals[j], i % 3 == 0 || j % 3 == 0 ? .5f : 0);
    return b;
}

float Dist(vec3 a, vec3 b) { return length(a - b); }

TEST(BezierPatch, CornersAreTheCornerControlPoints) {
    std::mt19937 rng(1);
    for (int n = 0; n < 20; n++) {
        BezierPatch b = RandomPatch(rng);
        EXPECT_LT(Dist(b.Point(0, 0), b.p[0][0]), 1e-6f);
        EXPECT_LT(Dist(b.Point(1, 0), b.p[3][0]), 1e-6f);
        EXPECT_LT(Dist(b.Point(0, 1), b.p[0][3]), 1e-6f);
        EXPECT_LT(Dist(b.Point(1, 1), b.p[3][3]), 1e-6f);
        EXPECT_LT(Dist(b.PointFromCoefficients(1, 1), b.p[3][3]), 1e-4f);  // sums of terms up to ~60
        EXPECT_LT(Dist(b.PointFromCoefficients(0, 0), b.p[0][0]), 1e-5f);
    }
    // and does not pass through the interior control points (the book's patch is lower inside)
    BezierPatch book = BookPatch();
    EXPECT_GT(Dist(book.Point(1 / 3.f, 1 / 3.f), book.p[1][1]), .1f);
}

TEST(BezierPatch, ControlPointAndCoefficientEvaluationsAgree) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0, 1);
    for (int n = 0; n < 50; n++) {
        BezierPatch b = RandomPatch(rng);
        for (int k = 0; k < 20; k++) {
            float s = u(rng), t = u(rng);
            EXPECT_LT(Dist(b.Point(s, t), b.PointFromCoefficients(s, t)), 2e-5f) << s << " " << t;
        }
    }
    // the coefficient of s^0 t^0 is P(0, 0); that of s^3 t^3 is the patch's "twist" of the book's M B M
    BezierPatch b = RandomPatch(rng);
    vec3 c[4][4];
    b.Coefficients(c);
    EXPECT_LT(Dist(c[3][3], b.p[0][0]), 1e-6f);
    EXPECT_LT(Dist(c[3][2], 3 * (b.p[0][1] - b.p[0][0])), 1e-5f);  // dP/dt at (0, 0)
}

TEST(BezierPatch, BoundariesAreTheCurvesOfTheBoundaryControlRows) {
    std::mt19937 rng(3);
    BezierPatch b = RandomPatch(rng);
    for (float u = 0; u <= 1.0001f; u += .05f) {
        EXPECT_LT(Dist(b.Point(u, 0), Bezier(b.p[0][0], b.p[1][0], b.p[2][0], b.p[3][0]).Point(u)), 1e-5f);
        EXPECT_LT(Dist(b.Point(u, 1), Bezier(b.p[0][3], b.p[1][3], b.p[2][3], b.p[3][3]).Point(u)), 1e-5f);
        EXPECT_LT(Dist(b.Point(0, u), Bezier(b.p[0][0], b.p[0][1], b.p[0][2], b.p[0][3]).Point(u)), 1e-5f);
        EXPECT_LT(Dist(b.Point(1, u), Bezier(b.p[3][0], b.p[3][1], b.p[3][2], b.p[3][3]).Point(u)), 1e-5f);
        for (int side = 0; side < 4; side++) {
            float s = side < 2 ? u : float(side - 2), t = side < 2 ? float(side) : u;
            EXPECT_LT(Dist(b.Point(s, t), b.Boundary(side).Point(u)), 1e-5f) << side;
        }
    }
    // an interior row's curve is not on the surface
    Bezier inner(b.p[0][1], b.p[1][1], b.p[2][1], b.p[3][1]);
    EXPECT_GT(Dist(b.Point(.5f, 1 / 3.f), inner.Point(.5f)), 1e-3f);
}

TEST(BezierPatch, NormalIsOrthogonalToFiniteDifferenceTangents) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(.05f, .95f);
    const float h = 1e-3f;
    for (int n = 0; n < 20; n++) {
        BezierPatch b = RandomPatch(rng);
        for (int k = 0; k < 10; k++) {
            float s = u(rng), t = u(rng);
            vec3 fs = (b.Point(s + h, t) - b.Point(s - h, t)) / (2 * h);
            vec3 ft = (b.Point(s, t + h) - b.Point(s, t - h)) / (2 * h);
            vec3 ds, dt;
            b.Tangents(s, t, ds, dt);
            EXPECT_LT(Dist(ds, fs), 2e-2f * (1 + length(fs)));
            EXPECT_LT(Dist(dt, ft), 2e-2f * (1 + length(ft)));
            vec3 nrm = b.Normal(s, t);
            EXPECT_NEAR(length(nrm), 1, 1e-4f);
            if (length(cross(fs, ft)) < 1e-2f * length(fs) * length(ft)) continue;  // nearly degenerate
            EXPECT_LT(std::fabs(dot(nrm, normalize(fs))), 1e-2f);
            EXPECT_LT(std::fabs(dot(nrm, normalize(ft))), 1e-2f);
            EXPECT_GT(dot(nrm, cross(fs, ft)), 0) << "normal is ds x dt";
        }
    }
    // the book's patch is symmetric and its centre normal points straight along z
    vec3 c = BookPatch().Normal(.5f, .5f);
    EXPECT_LT(Dist(c, vec3(0, 0, 1)), 1e-5f);
}

TEST(BezierPatch, NormalAtACollapsedCornerIsTheLimitFromInside) {
    // a triangular patch: the whole t = 0 edge is one point (as at the teapot's lid top)
    BezierPatch b = BookPatch();
    for (int i = 0; i < 4; i++) b.p[i][0] = vec3(0, -.75f, .5f);
    vec3 ds, dt;
    b.Tangents(.3f, 0, ds, dt);
    EXPECT_LT(length(ds), 1e-6f) << "the edge is a point";
    vec3 n = b.Normal(.3f, 0), inside = b.Normal(.3f, .01f);
    EXPECT_NEAR(length(n), 1, 1e-4f);
    EXPECT_GT(dot(n, inside), .95f);
    // a patch of points all on one line has no normal at all: a fixed fallback, still unit length
    BezierPatch line;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) line.p[i][j] = vec3(float(i + j), 0, 0);
    EXPECT_NEAR(length(line.Normal(.5f, .5f)), 1, 1e-5f);
}

TEST(BezierPatch, SubPatchesReproduceTheSurface) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0, 1);
    BezierPatch b = RandomPatch(rng), sub[4];
    b.Subdivide(sub);
    vec3 q[7][7];
    b.Subdivide49(q);
    EXPECT_LT(Dist(q[3][3], b.Point(.5f, .5f)), 1e-5f) << "the shared centre";
    EXPECT_LT(Dist(q[0][0], b.p[0][0]), 1e-6f);
    EXPECT_LT(Dist(q[6][6], b.p[3][3]), 1e-6f);
    for (int a = 0; a < 2; a++)
        for (int c = 0; c < 2; c++)
            for (int k = 0; k < 30; k++) {
                float s = u(rng), t = u(rng);
                EXPECT_LT(Dist(sub[a + 2 * c].Point(s, t), b.Point((a + s) / 2, (c + t) / 2)), 2e-5f)
                    << "sub-patch " << a + 2 * c;
            }
    // neighbours share their boundary
    for (float t = 0; t <= 1; t += .25f) EXPECT_LT(Dist(sub[0].Point(1, t), sub[1].Point(0, t)), 1e-5f);
    // moving a point of one sub-patch leaves the others alone (figure 18-7)
    BezierPatch moved = sub[1];
    moved.p[2][1] += vec3(0, 0, 1);
    EXPECT_GT(Dist(moved.Point(.6f, .4f), sub[1].Point(.6f, .4f)), .05f);
}

TEST(BezierPatch, TessellationIsAGridOnTheSurface) {
    BezierPatch b = BookPatch();
    std::vector<vec3> points, normals;
    std::vector<int3> triangles;
    std::vector<int4> quads;
    b.Tessellate(8, points, normals, &triangles, &quads);
    ASSERT_EQ(points.size(), 81u);
    ASSERT_EQ(normals.size(), 81u);
    EXPECT_EQ(triangles.size(), 128u);
    EXPECT_EQ(quads.size(), 64u);
    EXPECT_LT(Dist(points[2 * 9 + 5], b.Point(2 / 8.f, 5 / 8.f)), 1e-6f);
    EXPECT_LT(Dist(normals[4 * 9 + 4], b.Normal(.5f, .5f)), 1e-6f);
    // triangles wind counter-clockwise about the normal
    for (const int3 &tri : triangles) {
        vec3 n = cross(points[tri.i2] - points[tri.i1], points[tri.i3] - points[tri.i1]);
        EXPECT_GT(dot(n, normals[tri.i1] + normals[tri.i2] + normals[tri.i3]), 0);
    }
    for (const int4 &q : quads) {
        EXPECT_EQ(q.i2, q.i1 + 9);
        EXPECT_EQ(q.i4, q.i1 + 1);
    }
    b.Tessellate(0, points, normals, &triangles);  // res is at least 1
    EXPECT_EQ(points.size(), 4u);
    EXPECT_EQ(triangles.size(), 2u);
}

TEST(CoonsPatch, InterpolatesItsFourBoundaries) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> u(-2, 2);
    vec3 ring[12];
    for (vec3 &r : ring) r = vec3(u(rng), u(rng), u(rng));
    CoonsPatch c = CoonsPatch::FromRing(ring);
    ASSERT_TRUE(c.Connected());
    for (float x = 0; x <= 1.0001f; x += .05f) {
        EXPECT_LT(Dist(c.Point(x, 0), c.c[0].Point(x)), 1e-5f);
        EXPECT_LT(Dist(c.Point(x, 1), c.c[1].Point(x)), 1e-5f);
        EXPECT_LT(Dist(c.Point(0, x), c.c[2].Point(x)), 1e-5f);
        EXPECT_LT(Dist(c.Point(1, x), c.c[3].Point(x)), 1e-5f);
    }
    // the ring's order: c[1] runs from ring[9] to ring[6]
    EXPECT_LT(Dist(c.Point(0, 1), ring[9]), 1e-6f);
    EXPECT_LT(Dist(c.Point(1, 1), ring[6]), 1e-6f);
    // the tangents are those of finite differences, the normal orthogonal to them
    const float h = 1e-3f;
    vec3 ds, dt;
    c.Tangents(.3f, .6f, ds, dt);
    vec3 fs = (c.Point(.3f + h, .6f) - c.Point(.3f - h, .6f)) / (2 * h);
    vec3 ft = (c.Point(.3f, .6f + h) - c.Point(.3f, .6f - h)) / (2 * h);
    EXPECT_LT(Dist(ds, fs), 2e-2f * (1 + length(fs)));
    EXPECT_LT(Dist(dt, ft), 2e-2f * (1 + length(ft)));
    EXPECT_LT(std::fabs(dot(c.Normal(.3f, .6f), normalize(ds))), 1e-4f);
    // broken corners are reported
    c.c[3].p[0] += vec3(.1f, 0, 0);
    EXPECT_FALSE(c.Connected());
}

TEST(CoonsPatch, BilinearBoundariesGiveTheBilinearSurface) {
    // straight boundaries (control points a third of the way along): the plane's bilinear map
    vec3 p00(0, 0, 0), p10(2, 0, 0), p01(0, 2, 0), p11(2, 2, 1);
    auto straight = [](vec3 a, vec3 b) { return Bezier(a, lerp(a, b, 1 / 3.f), lerp(a, b, 2 / 3.f), b); };
    CoonsPatch c(straight(p00, p10), straight(p01, p11), straight(p00, p01), straight(p10, p11));
    for (float s = 0; s <= 1; s += .25f)
        for (float t = 0; t <= 1; t += .25f) {
            vec3 bilinear = lerp(lerp(p00, p10, s), lerp(p01, p11, s), t);
            EXPECT_LT(Dist(c.Point(s, t), bilinear), 1e-5f);
        }
}

// The shared asset folder beside the source tree holds the original; the project ships a copy.
std::string TeapotFile() { return std::string(ABINITIO_SOURCE_DIR) + "/assets/patches/teapot.bpt"; }

TEST(BezierPatchFile, TeapotHas32Patches) {
    std::ifstream probe(TeapotFile());
    if (!probe) GTEST_SKIP() << "teapot asset missing: " << TeapotFile();
    std::vector<BezierPatch> patches;
    std::string error;
    ASSERT_TRUE(ReadBezierPatches(TeapotFile(), patches, &error)) << error;
    ASSERT_EQ(patches.size(), 32u);
    // Newell's teapot: z up, rim at z = 2.4, radius 1.4 at the rim (x from the spout's -3 to 3.4)
    EXPECT_LT(Dist(patches[0].p[0][0], vec3(1.4f, 0, 2.4f)), 1e-5f);
    vec3 lo(1e9f, 1e9f, 1e9f), hi(-1e9f, -1e9f, -1e9f);
    for (const BezierPatch &b : patches)
        for (float s = 0; s <= 1; s += .125f)
            for (float t = 0; t <= 1; t += .125f) {
                vec3 q = b.Point(s, t);
                lo = vec3(std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z));
                hi = vec3(std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z));
                EXPECT_NEAR(length(b.Normal(s, t)), 1, 1e-3f);
            }
    EXPECT_NEAR(lo.z, 0, .01f);
    EXPECT_NEAR(hi.z, 3.15f, .02f);
    EXPECT_NEAR(lo.y, -2, .01f);
    EXPECT_NEAR(hi.y, 2, .01f);
    EXPECT_GT(hi.x, 3.3f);
    EXPECT_LT(lo.x, -2.9f);
}

// Writes text to a temporary file and returns its name.
std::string TempFile(const std::string &name, const std::string &text) {
    std::string path = testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(BezierPatchFile, BadFilesGiveErrorsNamingFileAndLine) {
    std::vector<BezierPatch> patches;
    std::string error;
    EXPECT_FALSE(ReadBezierPatches("/no/such/file.bpt", patches, &error));
    EXPECT_NE(error.find("/no/such/file.bpt"), std::string::npos) << error;
    std::string good = "1\n3 3\n";
    for (int k = 0; k < 16; k++) good += std::to_string(k) + " 0 1\n";
    std::string file = TempFile("good.bpt", good);
    ASSERT_TRUE(ReadBezierPatches(file, patches, &error)) << error;
    ASSERT_EQ(patches.size(), 1u);
    EXPECT_EQ(patches[0].p[1][2], vec3(6, 0, 1));
    // a bad point on line 5, wrong degrees on line 2, a truncated file, a bad count
    std::string badPoint = good;
    badPoint.replace(badPoint.find("2 0 1"), 5, "2 zero 1");
    file = TempFile("badpoint.bpt", badPoint);
    EXPECT_FALSE(ReadBezierPatches(file, patches, &error));
    EXPECT_NE(error.find(file + ":5:"), std::string::npos) << error;
    EXPECT_EQ(patches.size(), 1u) << "unchanged on failure";
    file = TempFile("degree.bpt", "1\n2 3\n");
    EXPECT_FALSE(ReadBezierPatches(file, patches, &error));
    EXPECT_NE(error.find(file + ":2:"), std::string::npos) << error;
    file = TempFile("short.bpt", good.substr(0, good.size() - 7));
    EXPECT_FALSE(ReadBezierPatches(file, patches, &error));
    EXPECT_NE(error.find(file + ":"), std::string::npos) << error;
    EXPECT_NE(error.find("ends within patch 1"), std::string::npos) << error;
    file = TempFile("count.bpt", "many\n");
    EXPECT_FALSE(ReadBezierPatches(file, patches, &error));
    EXPECT_NE(error.find(file + ":1:"), std::string::npos) << error;
}

}  // namespace
}  // namespace abinitio
