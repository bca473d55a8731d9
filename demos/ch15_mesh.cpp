// ch15_mesh.cpp — Mesh from File (book sections 15.1-15.5)
// Keenan Crane's "Spot" cow (assets/meshes/spot, public domain), read from its OBJ file by the book's
// ReadAsciiObj (sec 15.2: v/vt triplets become shared vertices), buffered by the Mesh class (one VBO
// of points, normals and uvs, one EBO), fitted into +/-1 and Phong shaded in eye space with normals
// through the normal matrix. The corner shows the Euler characteristic V-E+F and the genus computed
// from the mesh (sec 15.4): 2 and 0 for this closed, sphere-like surface. STL files (the stl variants,
// read by ReadSTL, sec 15.1) have one normal per facet and no uvs, so they are shown faceted.
// Differs from the book: Mesh's shader has `centroid` lit varyings: an outline pixel is shaded from inside.
// Keys and variants: see the registration below.
#include <algorithm>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Mesh.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"
#include "abinitio/Text.h"
#include "abinitio/Texture.h"
#include "kit/MeshScene.h"

using namespace abinitio;

namespace {

const char *meshFile = "meshes/spot/spot_triangulated.obj";
const char *asciiStlFile = "meshes/stl/Spider_ascii.stl", *binaryStlFile = "meshes/stl/Spider_binary.stl";
const char *textureFile = "meshes/spot/spot_texture.png";
using kit::mesh_scene::kBackground;
const vec3 plainColor(.5f, .68f, .95f);  // a cool blue, far from every colour of the texture

class MeshViewer : public Demo {
public:
    // Reads the variant's mesh and the cow's texture.
    bool Init() override {
        std::string error, texPath = FindAsset(textureFile);
        if (!ReadVariantMesh(&error)) return Fail(error);
        if (texPath.empty() || !mesh.ReadTexture(texPath, &error))
            status = texPath.empty() ? std::string("cannot find asset ") + textureFile : error;
        mesh.style.color = plainColor;
        ApplyVariant();
        return true;
    }
    // Each variant starts from its own switches (and file); the keys then toggle them.
    void VariantChanged() override {
        std::string error;
        if (!ReadVariantMesh(&error)) status = error;
        ApplyVariant();
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(kBackground.x, kBackground.y, kBackground.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        mesh.Display(camera);
        // Text scaled down with small windows so the line still fits (18 pixels from 400 high up).
        float size = std::clamp(float(Height()) / 22, 8.f, 18.f);
        if (genus >= 0)
            RenderText(size * .6f, Height() - 1.5f * size, vec3(1, 1, 1), size, "V-E+F = %d   genus %d",
                       euler, genus);
        else
            RenderText(size * .6f, Height() - 1.5f * size, vec3(1, 1, 1), size, "V-E+F = %d   not closed",
                       euler);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        MeshStyle &s = mesh.style;
        if (key == 'F') s.faceted = !s.faceted;
        if (key == 'T') s.useTexture = !s.useTexture;
        if (key == 'C') s.cullBackFaces = !s.cullBackFaces;
        if (key == 'X') s.useCleaver = !s.useCleaver;
    }

private:
    Mesh mesh;
    int euler = 0, genus = 0;
    // Three-quarter front view of the cow, 5 units away.
    Camera camera = kit::mesh_scene::StartCamera();

    // Reads the variant's file (the cow, or the spider of an stl variant) unless it is the one shown;
    // the topology is computed once per file, as it never changes.
    bool ReadVariantMesh(std::string *error) {
        const char *file = VariantIs("stl")          ? asciiStlFile
                           : VariantIs("stl-binary") ? binaryStlFile
                                                     : meshFile;
        std::string path = FindAsset(file);
        if (path.empty()) return *error = std::string("cannot find asset ") + file, false;
        if (path == mesh.file) return true;
        // The book's readers (Mesh.h): ReadAsciiObj gives shared vertices, one per v/vn/vt triplet,
        // and the triangles that index them (sec 15.2); ReadSTL (sec 15.1), here the form that welds
        // identical points, so V-E+F counts a closed mesh. Then unit size (sec 10.2); Mesh buffers them.
        std::vector<vec3> points, normals;
        std::vector<vec2> uvs;
        std::vector<int3> triangles;
        bool read = file == meshFile ? ReadAsciiObj(path, points, triangles, &normals, &uvs, error)
                                     : ReadSTL(path, points, triangles, error);
        if (!read) return false;
        SetUnitSize(points);
        // no normals in the file: average them per position, so a uv seam stays smooth
        if (normals.size() != points.size()) SetVertexNormalsByPosition(points, triangles, normals);
        if (!mesh.Set(points, triangles, &normals, &uvs))
            return *error = path + ": bad triangle index", false;
        mesh.file = path;
        euler = mesh.Euler();
        genus = mesh.Genus();
        return true;
    }
    void ApplyVariant() {
        MeshStyle &s = mesh.style;
        s.faceted = VariantIs("faceted") || VariantIs("stl") || VariantIs("stl-binary");
        s.useTexture = VariantIs("textured");
        s.cullBackFaces = s.useCleaver = VariantIs("culled");
        // The cut removes the half nearer the initial view (object z < 0), opening the inside to it.
        s.cleaver = vec4(-1, 0, 0, 0);
    }
};

ABINITIO_DEMO(MeshViewer,
              {.id = "mesh",
               .chapter = 15,
               .section = "15.1",
               .title = "Mesh from file: OBJ mesh, faceted vs smooth, texture, back-face culling",
               .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly; F: faceted; T: texture; "
                       "C: back-face culling; X: cleaving plane",
               .variants = {{"faceted", "sec 15.3: flat shading from dFdx/dFdy, no duplicated vertices"},
                            {"textured", "exercise 15.5: the texture through the mesh's uvs"},
                            {"culled", "sec 15.4: cut open, back faces culled: the background shows inside"},
                            {"stl", "sec 15.1: a mesh from an ASCII STL file, faceted"},
                            {"stl-binary", "sec 15.1: the same mesh from a binary STL file"}}});

}  // namespace
