// ch15_mesh_scene.cpp — Exercise: Multiple Meshes (book section 15.7)
// Several meshes in one scene, each a Mesh with its own toWorld: three copies of Keenan Crane's Spot
// (assets/meshes/spot) in red, green and blue. A click picks the mesh under the cursor by intersecting
// the pixel's ray with every triangle of every mesh (transformed by its toWorld; the nearest hit wins);
// the picked mesh is tinted lighter and follows the cursor with the Mover (sec 11.2, in the plane
// through its origin facing the viewer). A drag on empty space moves the camera instead.
// The "more sophisticated application" the exercise describes: O opens another mesh (there is no file
// dialog, so it adds the shipped Spot at the centre; a scene file can name any OBJ or STL), T cycles
// the picked mesh's texture through the shipped images, Delete or X deletes it, L lists the meshes,
// ctrl-S saves the scene and ctrl-L loads it. The scene file ($ABINITIO_SCENE, else ./abinitio.scene;
// format in SceneFile.h) is written to a temporary file and renamed over, so it is never half-written;
// a missing or malformed scene is reported by file and line and the current scene stays as it was.
// Differs from the book: no file dialog: O adds the shipped Spot (a scene file may name any OBJ or STL).
// Keys and variants: see the registration below.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "abinitio/Assets.h"
#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Mesh.h"
#include "abinitio/SceneFile.h"
#include "abinitio/Text.h"
#include "abinitio/Widgets.h"
#include "kit/MeshSceneLayout.h"

using namespace abinitio;

namespace {

const char *meshFile = "meshes/spot/spot_triangulated.obj";
// What T cycles through after "none".
const char *textureFiles[] = {"meshes/spot/spot_texture.png", "textures/chelsea.png", "textures/uvtest.png"};
const vec3 background(.18f, .2f, .24f);
// Saturated and far apart, so a probe can tell the meshes apart by their dominant channel.
const vec3 palette[] = {{.85f, .22f, .2f}, {.25f, .75f, .3f}, {.25f, .4f, .92f}, {.85f, .75f, .2f}};
constexpr int kPalette = 4;
using namespace abinitio::kit::mesh_scene_layout;  // kScale, the start meshes and camera
constexpr float kTint = .45f;  // how far the picked mesh's colour is lightened toward white

// A mesh of the scene and what was read into it (kept for saving).
struct Item {
    std::unique_ptr<Mesh> mesh;
    std::string texture;  // "" for none
    vec3 color;
};

// The file's name without its folder, for listings.
std::string Leaf(const std::string &path) { return std::filesystem::path(path).filename().string(); }

class MeshScene : public Demo {
public:
    // Three Spots side by side, turned differently so they read as separate objects.
    bool Init() override {
        spot = FindAsset(meshFile);
        if (spot.empty()) return Fail(std::string("cannot find asset ") + meshFile);
        for (int i = 0; i < 3; i++) {
            std::string error;
            if (!Add(spot, "", palette[i], StartToWorld(i), &error)) return Fail(error);
        }
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        for (size_t i = 0; i < items.size(); i++) {
            Item &it = items[i];
            // The picked mesh is lightened, keeping its hue (a texture, if any, is modulated instead).
            bool picked = int(i) == selected;
            it.mesh->style.color = picked ? it.color + (vec3(1, 1, 1) - it.color) * kTint : it.color;
            // A texture replaces the colour, so a picked textured mesh is lit more brightly instead.
            it.mesh->style.ambient = picked && !it.texture.empty() ? .45f : .15f;
            it.mesh->Display(camera);
        }
        glDisable(GL_DEPTH_TEST);
        // Status in the picture too (the window also shows it in its title), scaled for small windows.
        float size = std::clamp(float(Height()) / 26, 8.f, 16.f);
        std::string line =
            status.empty() ? std::to_string(items.size()) + " meshes; click one to pick it" : status;
        size_t fits = size_t(std::max(8.f, (Width() - size) / (size * .5f)));  // about half an em a letter
        if (line.size() > fits) line = line.substr(0, fits - 3) + "...";
        RenderText(size * .6f, Height() - 1.5f * size, vec3(1, 1, 1), size, "%s", line.c_str());
    }
    // Down on a mesh picks and grabs it; down elsewhere drops the pick and starts a camera drag.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (!down) {
            mover.Up();
            camera.MouseUp();
            return;
        }
        int hit = button == MouseLeft ? Pick(x, y) : -1;
        if (hit >= 0) {
            selected = hit;
            mover.Down(&items[hit].mesh->toWorld, x, y, camera.modelview, camera.persp, Width(), Height());
            status = "picked " + Name(hit);
        } else {
            Unpick();
            CameraButton(camera, x, y, button, down, mods);
        }
    }
    void MouseMove(float x, float y, int mods) override {
        MoverOrCameraMove(mover, camera, x, y, mods, Width(), Height());
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int mods) override {
        bool ctrl = mods & ModControl;
        if (key == 'S' && ctrl) Save();
        if (key == 'L') ctrl ? Load() : List();
        if (key == 'O') Open();
        if (key == 'T') NextTexture();
        if (key == Key::Delete || key == 'X') Delete();
    }

private:
    std::vector<Item> items;  // unique_ptrs: the Mover holds a pointer to a toWorld, which must not move
    int selected = -1;        // index into items, -1 for none
    int opened = 0;           // meshes added with O, to give each the next colour
    std::string spot;         // the shipped mesh's path
    Mover mover;
    Camera camera = StartCamera();

    // Reads a mesh (and its texture, if any) and appends it; false with *error naming the file.
    bool Add(const std::string &file, const std::string &texture, vec3 color, const mat4 &toWorld,
             std::string *error) {
        Item it{std::make_unique<Mesh>(), texture, color};
        if (!it.mesh->Read(file, error)) return false;
        if (!texture.empty() && !it.mesh->ReadTexture(texture, error)) return false;
        it.mesh->style.useTexture = !texture.empty();
        it.mesh->toWorld = toWorld;
        items.push_back(std::move(it));
        return true;
    }
    // "2 spot_triangulated.obj" — the 1-based index and the file.
    std::string Name(int i) const { return std::to_string(i + 1) + " " + Leaf(items[i].mesh->file); }
    void Unpick() {
        selected = -1;
        mover.Unset();
    }
    // The mesh whose triangles the pixel's ray meets first, or -1.
    int Pick(float x, float y) const {
        vec3 origin, dir;
        ScreenRay(x, y, camera.modelview, camera.persp, Width(), Height(), origin, dir);
        int best = -1;
        float bestD = 0;
        for (size_t i = 0; i < items.size(); i++) {
            const Mesh &m = *items[i].mesh;
            float d = RayMeshDistance(origin, dir, m.points, m.triangles, m.toWorld);
            if (d > 0 && (best < 0 || d < bestD)) best = int(i), bestD = d;
        }
        return best;
    }
    // O: there is no file dialog, so this "opens" the shipped mesh at the centre, in the next colour.
    void Open() {
        std::string error;
        vec3 color = palette[(3 + opened) % kPalette];
        if (!Add(spot, "", color, Translate(0, 0, .5f) * RotateY(150) * Scale(kScale), &error)) {
            status = error;
            return;
        }
        opened++;
        selected = int(items.size()) - 1;
        mover.Unset();
        status = "opened " + Name(selected);
    }
    // T: the picked mesh's next texture: none, then each shipped image, then none again.
    void NextTexture() {
        if (selected < 0) {
            status = "T: pick a mesh first";
            return;
        }
        Item &it = items[selected];
        if (it.mesh->uvs.empty()) {
            status = Name(selected) + " has no uvs to texture";
            return;
        }
        constexpr int n = sizeof textureFiles / sizeof *textureFiles;
        int current = -1;  // index of the current texture in the cycle, -1 for none
        for (int i = 0; i < n; i++)
            if (!it.texture.empty() && it.texture == FindAsset(textureFiles[i])) current = i;
        if (current + 1 >= n) {
            it.texture.clear();
            it.mesh->style.useTexture = false;
            status = Name(selected) + ": no texture";
            return;
        }
        std::string path = FindAsset(textureFiles[current + 1]), error;
        if (path.empty() || !it.mesh->ReadTexture(path, &error)) {
            status = path.empty() ? std::string("cannot find asset ") + textureFiles[current + 1] : error;
            return;
        }
        it.texture = path;
        it.mesh->style.useTexture = true;
        status = Name(selected) + ": texture " + Leaf(path);
    }
    // Delete or X: removes the picked mesh.
    void Delete() {
        if (selected < 0) {
            status = "delete: pick a mesh first";
            return;
        }
        status = "deleted " + Name(selected);
        items.erase(items.begin() + selected);
        Unpick();
    }
    // L: one line per mesh on stdout, and a summary in the status line.
    void List() {
        std::string summary = std::to_string(items.size()) + " meshes:";
        std::printf("%zu meshes in the scene:\n", items.size());
        for (size_t i = 0; i < items.size(); i++) {
            const Item &it = items[i];
            vec3 o = MatrixOrigin(it.mesh->toWorld);
            std::printf("%s%zu %s texture %s colour (%.2f %.2f %.2f) at (%.2f %.2f %.2f)\n",
                        int(i) == selected ? "*" : " ", i + 1, it.mesh->file.c_str(),
                        it.texture.empty() ? "-" : it.texture.c_str(), it.color.x, it.color.y, it.color.z,
                        o.x, o.y, o.z);
            summary += (i ? ", " : " ") + Name(int(i)) + (int(i) == selected ? "*" : "");
        }
        std::fflush(stdout);
        status = summary;
    }
    // ctrl-S: the scene, written atomically; paths made absolute so the file works from any folder.
    void Save() {
        std::vector<SceneEntry> entries;
        for (const Item &it : items) {
            std::error_code ec;
            auto absolute = [&](const std::string &p) {
                return p.empty() ? p : std::filesystem::absolute(p, ec).lexically_normal().string();
            };
            entries.push_back({absolute(it.mesh->file), absolute(it.texture), it.color, it.mesh->toWorld});
        }
        std::string path = SceneFile::DefaultPath(), error;
        if (!SceneFile::Write(path, entries, &error))
            status = "not saved: " + error;
        else
            status = "saved " + std::to_string(items.size()) + " meshes to " + path;
    }
    // A relative path in a scene is taken from the scene's folder, then the current one, then the assets.
    static std::string Resolve(const std::string &p, const std::string &sceneFile) {
        std::filesystem::path path(p);
        if (p.empty() || path.is_absolute()) return p;
        std::error_code ec;
        std::filesystem::path beside = std::filesystem::path(sceneFile).parent_path() / path;
        if (std::filesystem::exists(beside, ec)) return beside.string();
        if (std::filesystem::exists(path, ec)) return p;
        std::string asset = FindAsset(p);
        return asset.empty() ? p : asset;
    }
    // ctrl-L: parses the whole file and reads every mesh into a new scene, then swaps it in; on any
    // error the message names the file and line, and the current scene is left untouched.
    void Load() {
        std::string path = SceneFile::DefaultPath(), error;
        std::vector<SceneEntry> entries;
        if (!SceneFile::Read(path, &entries, &error)) {
            status = "not loaded: " + error;
            return;
        }
        std::vector<Item> loaded;
        std::swap(loaded, items);  // Add appends to items; the old scene waits in loaded
        for (const SceneEntry &e : entries) {
            std::string why;
            if (!Add(Resolve(e.mesh, path), Resolve(e.texture, path), e.color, e.toWorld, &why)) {
                std::swap(loaded, items);  // back to the old scene; the partial new one is dropped
                status = "not loaded: " + path + ":" + std::to_string(e.line) + ": " + why;
                return;
            }
        }
        Unpick();
        status = "loaded " + std::to_string(items.size()) + " meshes from " + path;
    }
};

ABINITIO_DEMO(
    MeshScene,
    {.id = "mesh-scene",
     .chapter = 15,
     .section = "15.7",
     .title = "Exercise: multiple meshes — pick by ray, move, open, texture, delete, save and load a scene",
     .keys = "click: pick a mesh; drag it: move (Mover); drag elsewhere: rotate the camera (shift or "
             "right: pan); wheel: dolly; O: add a mesh; T: next texture; Delete or X: delete; "
             "L: list; ctrl-S: save scene ($ABINITIO_SCENE or ./abinitio.scene); ctrl-L: load scene"});

}  // namespace
