// ch12_numbers.cpp — A Practical Use: numbering vertices (book section 12.7)
// Mislabelled vertices and wrong triangle indices are easier to find when every vertex shows its index.
// The half face of demos/data/face.txt (as read: before reflection, so the numbers are the file's own
// vertex indices) drawn as a wireframe, each vertex labelled in Display by
//     for (int n = 0; n < nPoints; n++) Number(points[n], camera.fullview, n, vec3(1, 0, 0), 12);
// i.e. in red at 12 pixels, with the number's baseline starting at the vertex's projection. Number
// draws from a texture of glyphs (Text.h's one atlas, ch. 17) rather than the book's image of digits.
// Differs from the book: Number draws from Text.h's glyph atlas (ch. 17), not the book's image of digits.
// Keys and variants: see the registration below.
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/Embedded.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/Text.h"
#include "kit/Cube.h"
#include "kit/NumbersScene.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

class Numbers : public Demo {
public:
    bool Init() override { return BuildMesh() || Fail(why); }
    void VariantChanged() override { status = BuildMesh() ? "" : why; }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // The wireframe and vertex dots, then every vertex's number over them.
    void Display(double) override {
        glClearColor(.96f, .96f, .94f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.fullview, Width(), Height());
        for (const std::pair<int, int> &e : edges)
            Line(points[e.first], points[e.second], 1.5f, vec3(.35f, .4f, .5f));
        for (vec3 p : points) Disk(p, 5, vec3(.1f, .2f, .6f));
        int nPoints = int(points.size());
        for (int n = 0; n < nPoints; n++) Number(points[n], camera.fullview, n, vec3(1, 0, 0), 12);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }

private:
    std::vector<vec3> points;
    std::set<std::pair<int, int>> edges;  // each triangle edge once, lower index first
    std::string why;
    Camera camera = kit::numbers_scene::FaceCamera();

    // The variant's points and the edges of its triangles (the half face sized to +/-1, or the cube's
    // faces); false with why if face.txt is missing or malformed.
    bool BuildMesh() {
        points.clear();
        edges.clear();
        std::vector<int3> triangles;
        if (VariantIs("cube")) {
            points.assign(std::begin(cube::points), std::end(cube::points));
            for (int f = 0; f < cube::nFaces; f++)
                for (int k = 0; k < 4; k++) AddEdge(cube::faces[f][k], cube::faces[f][(k + 1) % 4]);
            camera = kit::numbers_scene::CubeCamera(camera.Width(), camera.Height());
            return true;
        }
        const char *text = EmbeddedText("face.txt");
        std::vector<int2> creases;
        if (!text) {
            why = "face.txt is not embedded in this build";
            return false;
        }
        if (!ReadFaceData(text, points, triangles, creases, &why)) {
            why = "face.txt " + why;
            return false;
        }
        SetUnitSize(points);
        for (int3 t : triangles) AddEdge(t.i1, t.i2), AddEdge(t.i2, t.i3), AddEdge(t.i3, t.i1);
        camera = kit::numbers_scene::FaceCamera(camera.Width(), camera.Height());
        return true;
    }
    void AddEdge(int a, int b) { edges.insert(a < b ? std::make_pair(a, b) : std::make_pair(b, a)); }
};

ABINITIO_DEMO(Numbers, {.id = "numbers",
                        .chapter = 12,
                        .section = "12.7",
                        .title = "Vertex indices drawn as numbers",
                        .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly",
                        .variants = {{"cube", "the cube's 8 corners numbered 0-7 (demos/kit/Cube.h)"}}});

}  // namespace
