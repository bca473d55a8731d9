// The Mesh class (secs 15.1-15.5): Spot reads as a closed genus-0 surface whose uv-seam copies share
// one normal, bad files are reported by name and leave a mesh that draws nothing, moves transfer the
// GL objects without deleting them twice, the normal matrix keeps lighting right under non-uniform
// scale, culling removes clockwise triangles, and the hierarchy composes transforms.
#include "abinitio/Mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <tuple>
#include <type_traits>
#include <utility>

#include "Harness.h"
#include "abinitio/MeshIO.h"
#include "abinitio/Texture.h"

namespace abinitio::test {
namespace {

// A headless core context and a single-sampled target; each test must end without GL errors.
class MeshTest : public testing::Test {
protected:
    static constexpr int W = 200, H = 200;
    RenderTarget target;
    void SetUp() override {
        std::string error;
        ASSERT_TRUE(CleanCoreContext());
        ASSERT_TRUE(target.Create(W, H, 0, &error)) << error;
    }
    void TearDown() override { EXPECT_EQ(GLErrorCount(), 0); }
    // Draws mesh with view and a 30-degree perspective over a black background.
    Image Draw(const Mesh &mesh, const mat4 &view = Translate(0, 0, -5)) {
        glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
        glViewport(0, 0, W, H);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        mesh.Display(view, Perspective(30, float(W) / H, .1f, 100));
        return target.Read();
    }
    static int Lit(const Image &image) {
        int n = 0;
        for (int y = 0; y < image.height; y++)
            for (int x = 0; x < image.width; x++) n += Distance(Pixel(image, x, y), {0, 0, 0}) > 0;
        return n;
    }
};

std::string SpotFile() { return FindAsset("meshes/spot/spot_triangulated.obj"); }

// A unit UV sphere with exact normals (the points themselves).
void Sphere(int slices, int stacks, std::vector<vec3> &points, std::vector<int3> &triangles) {
    for (int j = 0; j <= stacks; j++)
        for (int i = 0; i <= slices; i++) {
            float theta = float(M_PI) * j / stacks, phi = 2 * float(M_PI) * i / slices;
            points.push_back(
                vec3(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)));
        }
    for (int j = 0; j < stacks; j++)
        for (int i = 0; i < slices; i++) {
            int a = j * (slices + 1) + i, b = a + 1, c = a + slices + 1, d = c + 1;
            triangles.push_back(int3(a, c, b));  // counter-clockwise seen from outside
            triangles.push_back(int3(b, c, d));
        }
}

TEST_F(MeshTest, SpotIsAClosedGenusZeroSurfaceFittedIntoUnitSize) {
    Mesh mesh;
    std::string error;
    ASSERT_TRUE(mesh.Read(SpotFile(), &error)) << error;
    EXPECT_EQ(mesh.triangles.size(), 5856u);
    EXPECT_EQ(mesh.uvs.size(), mesh.points.size());
    EXPECT_EQ(mesh.normals.size(), mesh.points.size());
    EXPECT_EQ(mesh.Euler(), 2);
    EXPECT_EQ(mesh.Genus(), 0);
    float extent = 0;
    for (vec3 p : mesh.points) extent = std::max({extent, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    EXPECT_NEAR(extent, 1, 1e-4);
    EXPECT_NE(mesh.Vao(), 0u);
    EXPECT_GT(Lit(Draw(mesh)), W * H / 10);
}

// Spot has no normals and its uv seams split its points: every copy of a point gets the same
// normal, so the smooth cow shows no crease along a seam (sec 15.2: normals averaged per vertex).
TEST_F(MeshTest, SpotSeamCopiesShareOneNormal) {
    Mesh mesh;
    std::string error;
    ASSERT_TRUE(mesh.Read(SpotFile(), &error)) << error;
    std::map<std::tuple<float, float, float>, std::vector<int>> copies;
    for (int i = 0; i < int(mesh.points.size()); i++) {
        vec3 p = mesh.points[i];
        copies[{p.x, p.y, p.z}].push_back(i);
    }
    int seamPoints = 0, split = 0;
    for (const auto &[p, ids] : copies) {
        if (ids.size() < 2) continue;
        seamPoints++;
        for (int i : ids) {
            if (i != ids[0]) {
                EXPECT_NE(mesh.uvs[i], mesh.uvs[ids[0]]) << "a copy only where the uv differs";
            }
            split += mesh.normals[i] != mesh.normals[ids[0]];
        }
    }
    printf("spot: %zu points at %zu positions, %d on a seam\n", mesh.points.size(), copies.size(),
           seamPoints);
    EXPECT_GT(seamPoints, 50) << "spot's uv seams split its points";
    EXPECT_EQ(split, 0) << "seam copies with a normal of their own";
    Draw(mesh);
}

TEST_F(MeshTest, StlIsWeldedAndDrawnFaceted) {
    std::filesystem::create_directories(OutputDir());
    std::string file = OutputDir() + "/tetrahedron.stl", error;
    std::vector<vec3> points = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    std::vector<int3> triangles = {{0, 1, 3}, {0, 2, 1}, {0, 3, 2}, {1, 2, 3}};
    ASSERT_TRUE(WriteSTL(file, points, triangles, true, &error)) << error;
    Mesh mesh;
    ASSERT_TRUE(mesh.Read(file, &error)) << error;
    EXPECT_EQ(mesh.points.size(), 4u) << "the STL's repeated corners were not welded";
    EXPECT_EQ(mesh.Euler(), 2);
    EXPECT_EQ(mesh.Genus(), 0);
    EXPECT_TRUE(mesh.style.faceted);
    EXPECT_GT(Lit(Draw(mesh, Translate(0, 0, -6) * RotateY(30))), 2000);
}

// An STL read as its points alone (what `abinitio view` does) is drawn with glDrawArrays and no index
// buffer, and looks exactly as the welded, indexed mesh drawn faceted.
TEST_F(MeshTest, StlTriangleSoupLooksAsTheWeldedMesh) {
    std::filesystem::create_directories(OutputDir());
    std::string file = OutputDir() + "/tetrahedron-soup.stl", error;
    std::vector<vec3> points = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    std::vector<int3> triangles = {{0, 1, 3}, {0, 2, 1}, {0, 3, 2}, {1, 2, 3}};
    ASSERT_TRUE(WriteSTL(file, points, triangles, true, &error)) << error;
    Mesh welded, soup;
    ASSERT_TRUE(welded.Read(file, &error)) << error;
    MeshData data;
    ASSERT_TRUE(ReadMeshFile(file, data, {.weldStl = false, .stlPointsOnly = true}, &error)) << error;
    EXPECT_EQ(data.points.size(), 12u);
    EXPECT_TRUE(data.normals.empty() && data.triangles.empty()) << "nothing but the points is made";
    ASSERT_TRUE(soup.SetTriangleSoup(std::move(data.points)));
    EXPECT_EQ(soup.TriangleCount(), 4u);
    EXPECT_FALSE(soup.Empty());
    EXPECT_EQ(soup.Ebo(), 0u) << "a soup needs no index buffer";
    EXPECT_EQ(soup.Euler(), 2) << "welded for the count, as an indexed mesh is";
    mat4 view = Translate(0, 0, -6) * RotateY(30);
    Image a = Draw(welded, view), b = Draw(soup, view);
    EXPECT_GT(Lit(b), 2000);
    int differing = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) differing += Distance(Pixel(a, x, y), Pixel(b, x, y)) > 2;
    EXPECT_EQ(differing, 0);
    soup.style.faceted = false;  // no normals to smooth with: still faceted
    Image c = Draw(soup, view);
    differing = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) differing += Distance(Pixel(a, x, y), Pixel(c, x, y)) > 2;
    EXPECT_EQ(differing, 0);
    EXPECT_FALSE(soup.SetTriangleSoup({vec3(0, 0, 0), vec3(1, 0, 0)})) << "not a multiple of three";
    EXPECT_TRUE(soup.Empty());
}

TEST_F(MeshTest, BadFilesAreReportedByNameAndDrawNothing) {
    std::string missing = "/nonexistent/folder/cow.obj", bad = OutputDir() + "/garbage-mesh.obj", error;
    std::filesystem::create_directories(OutputDir());
    std::ofstream(bad) << "this is not\nan obj file f 1 2\nf 9 9 9\n";
    for (const std::string &file : {missing, bad, std::string("/tmp/cow.xyz"), OutputDir() + "/empty.stl"}) {
        if (file.ends_with("empty.stl")) std::ofstream(file).close();
        Mesh mesh;
        EXPECT_FALSE(mesh.Read(file, &error)) << file;
        EXPECT_NE(error.find(file), std::string::npos) << "error does not name the file: " << error;
        EXPECT_TRUE(mesh.Empty());
        EXPECT_EQ(mesh.Vao(), 0u);
        EXPECT_EQ(Lit(Draw(mesh)), 0) << "a mesh that failed to read drew something";
    }
    // A failed read leaves a good mesh as it was.
    Mesh mesh;
    ASSERT_TRUE(mesh.Read(SpotFile(), &error)) << error;
    Image before = Draw(mesh);
    EXPECT_FALSE(mesh.Read(missing, &error));
    EXPECT_EQ(mesh.triangles.size(), 5856u);
    EXPECT_EQ(MeanDifference(before, Draw(mesh)), 0);
    EXPECT_FALSE(mesh.ReadTexture("/nonexistent/cow.png", &error));
    EXPECT_NE(error.find("/nonexistent/cow.png"), std::string::npos) << error;
}

TEST_F(MeshTest, MovesTransferTheGLObjectsWithoutDeletingThemTwice) {
    static_assert(!std::is_copy_constructible_v<Mesh> && !std::is_copy_assignable_v<Mesh>);
    static_assert(std::is_nothrow_move_constructible_v<Mesh>);
    std::string error;
    auto a = std::make_unique<Mesh>();
    ASSERT_TRUE(a->Read(SpotFile(), &error)) << error;
    Image before = Draw(*a);
    GLuint vao = a->Vao(), vbo = a->Vbo(), ebo = a->Ebo();
    Mesh b(std::move(*a));
    EXPECT_EQ(a->Vao(), 0u);
    EXPECT_EQ(a->Vbo(), 0u);
    EXPECT_TRUE(a->Empty());
    EXPECT_EQ(b.Vao(), vao);
    a.reset();  // the moved-from mesh must not delete what b now owns
    EXPECT_TRUE(glIsVertexArray(vao) && glIsBuffer(vbo) && glIsBuffer(ebo));
    EXPECT_EQ(MeanDifference(before, Draw(b)), 0);
    {
        Mesh c;
        c = std::move(b);
        EXPECT_EQ(c.Vao(), vao);
        EXPECT_EQ(MeanDifference(before, Draw(c)), 0);
        EXPECT_EQ(Lit(Draw(b)), 0);
    }
    EXPECT_FALSE(glIsVertexArray(vao) || glIsBuffer(vbo) || glIsBuffer(ebo))
        << "c did not delete its objects";
    // Re-buffering replaces the objects rather than adding to them.
    Mesh d;
    ASSERT_TRUE(d.Read(SpotFile(), &error));
    GLuint first = d.Vao();
    d.Buffer();
    EXPECT_FALSE(first != d.Vao() && glIsVertexArray(first)) << "Buffer() leaked the previous VAO";
}

// Under modelview = Translate * Scale(1, .4, 1) a sphere becomes an ellipsoid; its shading must follow
// the ellipsoid's true normal (inverse transpose), not the modelview-transformed one.
TEST_F(MeshTest, NormalMatrixKeepsLightingRightUnderNonUniformScale) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    Sphere(128, 64, points, triangles);
    Mesh mesh;
    ASSERT_TRUE(mesh.Set(points, triangles, &points));
    const vec3 s(1, .4f, 1), c(0, 0, -5), light(0, 6, -5);
    mesh.toWorld = Scale(s);
    mesh.style = {.color = vec3(1, 1, 1), .light = light, .ambient = .1f, .diffuse = .9f, .specular = 0};
    Image image = Draw(mesh);
    float t = std::tan(15 * float(M_PI) / 180);
    int checked = 0;
    // Pixels up the middle column, over the upper half of the ellipsoid.
    for (int py = H / 2 + 2; py < H; py += 3) {
        vec3 d((2 * (W / 2 + .5f) / W - 1) * t, (2 * (py + .5f) / H - 1) * t, -1);
        // |(t d - c) / s| = 1: a quadratic in t
        vec3 ds(d.x / s.x, d.y / s.y, d.z / s.z), cs(c.x / s.x, c.y / s.y, c.z / s.z);
        float A = dot(ds, ds), B = -2 * dot(ds, cs), C = dot(cs, cs) - 1, disc = B * B - 4 * A * C;
        if (disc <= 0) continue;
        float hit = (-B - std::sqrt(disc)) / (2 * A);
        vec3 q = d * hit, u = q - c, onSphere(u.x / s.x, u.y / s.y, u.z / s.z);
        vec3 right = normalize(vec3(onSphere.x / s.x, onSphere.y / s.y, onSphere.z / s.z));
        vec3 wrong = normalize(vec3(onSphere.x * s.x, onSphere.y * s.y, onSphere.z * s.z));
        vec3 L = normalize(light - q);
        float expected = 255 * (.1f + .9f * std::max(0.f, dot(right, L)));
        float mistaken = 255 * (.1f + .9f * std::max(0.f, dot(wrong, L)));
        if (std::fabs(expected - mistaken) < 25) continue;  // only points where the two disagree
        if (std::fabs(onSphere.y) > .97f) continue;         // the pole's tessellation is coarse
        Rgb p = Pixel(image, W / 2, py);
        EXPECT_NEAR(p.g, expected, 8) << "pixel y " << py << ": normal-by-modelview would give " << mistaken;
        checked++;
    }
    EXPECT_GT(checked, 5) << "too few pixels where correct and wrong normals differ";
}

TEST_F(MeshTest, CullingRemovesClockwiseTriangles) {
    Mesh mesh;
    std::vector<vec3> points = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {-1, 1, 0}};
    ASSERT_TRUE(mesh.Set(points, {int3(0, 1, 2), int3(0, 3, 2)}));  // the second is clockwise
    int both = Lit(Draw(mesh));
    mesh.style.cullBackFaces = true;
    int front = Lit(Draw(mesh));
    EXPECT_GT(both, front + 1000);
    EXPECT_GT(front, 1000);
    EXPECT_FALSE(glIsEnabled(GL_CULL_FACE)) << "Display left culling enabled";
}

TEST(MeshHierarchy, ChildrenFollowTheirParentAndSurviveMoves) {
    Mesh parent, child;
    parent.AddChild(&child);
    child.wrtParent = Translate(1, 0, 0);
    parent.SetToWorld(Translate(0, 2, 0));
    EXPECT_EQ(MatrixOrigin(child.toWorld), vec3(1, 2, 0));
    Mesh moved(std::move(parent));
    EXPECT_EQ(child.parent, &moved);
    ASSERT_EQ(moved.children.size(), 1u);
    {
        Mesh temp(std::move(child));
        EXPECT_EQ(moved.children[0], &temp);
    }
    EXPECT_TRUE(moved.children.empty()) << "a destroyed child stayed in its parent's list";
}

}  // namespace
}  // namespace abinitio::test
