// abinitio view: one mesh file (OBJ or STL) in a window or rendered to a PNG, with the mesh demo's
// shading (sec. 15): drag rotates, shift-drag moves, wheel dollies; F faceted, C back-face culling.
#include <algorithm>
#include <cstdio>

#include "abinitio/Camera.h"
#include "abinitio/Headless.h"
#include "abinitio/Main.h"
#include "abinitio/Mesh.h"
#include "abinitio/Text.h"
#include "abinitio/ToolCommands.h"
#include "abinitio/ToolOptions.h"
#include "abinitio/Window.h"

namespace abinitio::tool {

namespace {

// What the viewer shows; set before the viewer demo is created.
struct ViewSettings {
    std::string mesh, texture;
    bool faceted = false;
} settings;

// A demo outside the registry: the mesh of `settings`, through the Camera.
class MeshViewer : public Demo {
public:
    // Reads the mesh (and texture); a bad file fails Init with the reader's message, which names it.
    bool Init() override {
        std::string error;
        if (!mesh.Read(settings.mesh, &error)) return Fail(error);
        if (!settings.texture.empty() && !mesh.ReadTexture(settings.texture, &error)) return Fail(error);
        // A texture needs uvs; an STL (or an OBJ without vt) would otherwise render plain without a word.
        if (!settings.texture.empty() && mesh.uvs.empty())
            std::fprintf(stderr,
                         "abinitio view: warning: %s has no texture coordinates (uvs), so --texture %s is "
                         "not shown\n",
                         settings.mesh.c_str(), settings.texture.c_str());
        mesh.style.color = vec3(.75f, .78f, .85f);
        if (settings.faceted) mesh.style.faceted = true;  // STL files are faceted already
        size_t slash = settings.mesh.find_last_of('/');
        label = (slash == std::string::npos ? settings.mesh : settings.mesh.substr(slash + 1)) + ": " +
                std::to_string(mesh.points.size()) + " vertices, " + std::to_string(mesh.triangles.size()) +
                " triangles, V-E+F = " + std::to_string(mesh.Euler());
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(.18f, .2f, .24f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        mesh.Display(camera);
        float size = std::clamp(float(Height()) / 30, 8.f, 16.f);
        RenderText(size * .6f, Height() - 1.5f * size, vec3(1, 1, 1), size, "%s", label.c_str());
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (down)
            camera.MouseDown(x, y, mods & ModShift, mods & ModControl, button == MouseRight);
        else
            camera.MouseUp();
    }
    void MouseMove(float x, float y, int mods) override {
        if (camera.down) camera.MouseDrag(x, y, mods & ModShift);
    }
    void MouseWheel(float spin, int mods) override { camera.MouseWheel(spin, mods & ModShift); }
    void Key(int key, int) override {
        if (key == 'F') mesh.style.faceted = !mesh.style.faceted;
        if (key == 'C') mesh.style.cullBackFaces = !mesh.style.cullBackFaces;
    }

private:
    Mesh mesh;
    std::string label;
    Camera camera{1, 1, vec3(15, -30, 0), vec3(0, 0, -5), 30};
};

}  // namespace

int View(const Args &args) {
    Options o(args, {"--texture", "--out", "--size"}, {"--faceted"});
    if (!o.error.empty()) {
        std::fprintf(stderr, "abinitio view: %s (see 'abinitio view --help')\n", o.error.c_str());
        return 2;
    }
    if (o.help) {
        PrintHelp(
            "usage: abinitio view FILE.obj|FILE.stl [--texture IMAGE] [--faceted] [--out FILE.png] [--size "
            "WxH]\n"
            "  shows a mesh in a window (drag: rotate, shift-drag: move, wheel: dolly, F: faceted,\n"
            "  C: back-face culling), or with --out renders it headless to a PNG (default 512x512).");
        return 0;
    }
    if (o.positional.size() != 1) {
        std::fprintf(stderr, "abinitio view: needs exactly one mesh file (see 'abinitio view --help')\n");
        return 2;
    }
    settings = {o.positional[0], o.Get("--texture"), o.Has("--faceted")};
    DemoInfo info{.id = "view", .chapter = 15, .section = "15.2", .title = "view " + settings.mesh};
    info.create = [] { return std::unique_ptr<Demo>(new MeshViewer); };
    int width = 512, height = 512;
    if (o.Has("--size") && !ParseSize(o.Get("--size"), width, height)) {
        std::fprintf(stderr, "abinitio view: %s\n", SizeError(o.Get("--size")).c_str());
        return 2;
    }
    if (!o.Has("--out")) {
        if (!DisplayAvailable()) {
            std::fprintf(stderr, "abinitio view: no display (DISPLAY is not set); add --out FILE.png\n");
            return 1;
        }
        WindowOptions w;
        w.info = &info;
        w.width = width, w.height = height;
        return RunWindow(w);
    }
    RenderRequest r;
    r.info = &info;
    r.width = width, r.height = height;
    RenderResult result;
    std::string error;
    if (!RenderDemo(r, result, &error) || !WritePNG(o.Get("--out"), result.image, &error)) {
        std::fprintf(stderr, "abinitio view: %s\n", error.c_str());
        return 1;
    }
    return result.glErrors ? 1 : 0;
}

}  // namespace abinitio::tool
