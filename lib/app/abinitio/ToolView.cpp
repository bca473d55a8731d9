// abinitio view: one mesh file (OBJ or STL) in a window or rendered to a PNG, with the mesh demo's
// shading (sec. 15): drag rotates, shift-drag moves, wheel dollies; F faceted, C back-face culling,
// E the Euler characteristic V-E+F in the label.
// Big meshes are made fast to show: an STL is read as its points alone and drawn with glDrawArrays
// (no welding, no normals, no index buffer: drawn faceted, it looks the same), the arrays are moved
// rather than copied, the label's V-E+F waits until after the first frame (window)
// or a key (E), and multisampling is off by default. An OBJ of points without faces is drawn as dots.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

#include "abinitio/Camera.h"
#include "abinitio/Headless.h"
#include "abinitio/Main.h"
#include "abinitio/Mesh.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/Text.h"
#include "abinitio/ToolCommands.h"
#include "abinitio/ToolOptions.h"
#include "abinitio/Window.h"

namespace abinitio::tool {

namespace {

// Meshes of more triangles than this are big: 4x multisampling would cost them about a second per
// million triangles on llvmpipe, and V-E+F (welding the points first) about half a second.
constexpr size_t kBigMesh = 200000;

// The colour of the surface, or of a point cloud's dots.
const vec3 kColor(.75f, .78f, .85f);

// What the viewer shows; set before the viewer demo is created.
struct ViewSettings {
    std::string mesh, texture;
    bool faceted = false;
    bool window = false;  // in a window V-E+F is found after the first frame; for --out only on key E
    int samples = 4;
    MeshData data;  // read before the GL context exists, so its size can choose the sample count
} settings;

// Says on stderr what is being done when it takes longer than a second, and then how long it took.
class SlowStepNotice {
public:
    explicit SlowStepNotice(std::string step) : step(std::move(step)), watcher([this] { Watch(); }) {}
    ~SlowStepNotice() {
        {
            std::lock_guard<std::mutex> lock(mutex);
            done = true;
        }
        wake.notify_one();
        watcher.join();
        std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        if (said) std::fprintf(stderr, "abinitio view: %s: done in %.1f s\n", step.c_str(), took.count());
    }

private:
    // Waits a second for the step to end; if it has not, says what it is.
    void Watch() {
        std::unique_lock<std::mutex> lock(mutex);
        if (wake.wait_for(lock, std::chrono::seconds(1), [this] { return done; })) return;
        said = true;
        std::fprintf(stderr, "abinitio view: %s ...\n", step.c_str());
    }
    std::string step;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::mutex mutex;
    std::condition_variable wake;
    bool done = false, said = false;
    std::thread watcher;  // last, so it starts once the rest is ready
};

// The file name without its folders.
std::string BaseName(const std::string &path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// True for a file name ending in .stl, in any case.
bool IsStl(const std::string &path) { return FileExtension(path) == ".stl"; }

// Reads the mesh file as the viewer shows it: an STL as its points alone (a triangle soup).
bool ReadForView(const std::string &file, MeshData &data, std::string *error) {
    return ReadMeshFile(file, data, {.weldStl = false, .stlPointsOnly = true, .pointCloud = true}, error);
}

// The triangles of what ReadForView read: a soup's are a third of its points.
size_t TrianglesRead(const std::string &file, const MeshData &data) {
    return IsStl(file) ? data.points.size() / 3 : data.triangles.size();
}

// A demo outside the registry: the mesh of `settings`, through the Camera.
class MeshViewer : public Demo {
public:
    // Buffers the mesh read beforehand (and reads the texture); a bad texture fails Init with the
    // reader's message, which names it.
    bool Init() override {
        std::string error;
        // View read the mesh before the first Init; a demo made again reads it again
        if (settings.data.points.empty() && !ReadForView(settings.mesh, settings.data, &error))
            return Fail(error);
        stl = IsStl(settings.mesh);
        if (!stl && settings.data.triangles.empty()) return InitCloud();
        big = TrianglesRead(settings.mesh, settings.data) > kBigMesh;
        {
            SlowStepNotice notice("buffering " + BaseName(settings.mesh));
            bool ok = stl ? mesh.SetTriangleSoup(std::move(settings.data.points))
                          : mesh.Set(std::move(settings.data));
            settings.data = MeshData();
            if (!ok)
                return Fail(settings.mesh + (stl ? ": points not a multiple of 3" : ": bad triangle index"));
        }
        if (!settings.texture.empty() && !mesh.ReadTexture(settings.texture, &error)) return Fail(error);
        // A texture needs uvs; an STL (or an OBJ without vt) would otherwise render plain without a word.
        if (!settings.texture.empty() && mesh.uvs.empty())
            std::fprintf(stderr,
                         "abinitio view: warning: %s has no texture coordinates (uvs), so --texture %s is "
                         "not shown\n",
                         settings.mesh.c_str(), settings.texture.c_str());
        mesh.style.color = kColor;
        mesh.style.faceted = settings.faceted || stl;  // an STL model's facets are its shape (sec 15.1)
        if (!big) FindTopology();
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        if (frames == 1 && settings.window && !euler && cloud.empty()) FindTopology();  // first frame shown
        if (settings.samples > 0)
            glEnable(GL_MULTISAMPLE);
        else
            glDisable(GL_MULTISAMPLE);  // a window's framebuffer is multisampled regardless
        glClearColor(.18f, .2f, .24f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        if (!cloud.empty()) {
            DisplayCloud();
        } else if (frames++ == 0 && big) {
            SlowStepNotice notice("drawing " + std::to_string(mesh.TriangleCount()) + " triangles");
            mesh.Display(camera);
            glFinish();  // the drawing happens here, not in the call
        } else {
            mesh.Display(camera);
        }
        float size = std::clamp(float(Height()) / 30, 8.f, 16.f);
        RenderText(size * .6f, Height() - 1.5f * size, vec3(1, 1, 1), size, "%s", Label().c_str());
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
        if (key == 'E' && !euler && cloud.empty()) FindTopology();
    }

private:
    // Welds the points (an STL is read unwelded, an OBJ split at seams) and finds V-E+F of the surface.
    void FindTopology() {
        SlowStepNotice notice("finding V-E+F");
        std::vector<int> remap;
        weldedPoints = WeldPoints(mesh.points, remap);
        euler = EulerCharacteristic(weldedPoints, RemapTriangles(mesh.IndexedTriangles(), remap));
    }
    // A file of points without faces (a scan's point cloud): the points, drawn as dots.
    bool InitCloud() {
        cloud = std::move(settings.data.points);
        settings.data = MeshData();
        static const char *vertex = R"(
            #version 410 core
            in vec3 point;
            uniform mat4 view;
            uniform float size;
            void main() {
                gl_Position = view * vec4(point, 1);
                gl_PointSize = size;
            }
        )";
        static const char *pixel = R"(
            #version 410 core
            uniform vec3 color;
            out vec4 pColor;
            void main() { pColor = vec4(color, 1); }
        )";
        cloudProgram.Reset(LinkProgramViaCode(&vertex, &pixel));
        if (!cloudProgram) return Fail("view: the point shader failed");
        cloudVao.Create();
        cloudVbo.Create(GL_ARRAY_BUFFER, cloud.data(), cloud.size() * sizeof(vec3));
        VertexAttribPointer(cloudProgram, "point", 3, 0, (void *)0);
        glBindVertexArray(0);
        // a few pixels a dot, fewer the more there are, so that a dense scan stays readable
        size_t n = cloud.size();
        SetUniform(cloudProgram, "size", n > 100000 ? 1.f : n > 10000 ? 2.f : 4.f);
        SetUniform(cloudProgram, "color", kColor);
        return true;
    }
    // The points as dots, through the camera.
    void DisplayCloud() {
        glUseProgram(cloudProgram);
        SetUniform(cloudProgram, "view", camera.fullview);
        glEnable(GL_PROGRAM_POINT_SIZE);
        cloudVao.Bind();
        glDrawArrays(GL_POINTS, 0, GLsizei(cloud.size()));
        glBindVertexArray(0);
        glDisable(GL_PROGRAM_POINT_SIZE);
        frames++;
    }
    // "file: V vertices, T triangles, V-E+F = X": an OBJ's vertices as read, an STL's once welded.
    std::string Label() const {
        if (!cloud.empty())
            return BaseName(settings.mesh) + ": " + std::to_string(cloud.size()) + " points, no faces";
        std::string text = BaseName(settings.mesh) + ": ";
        if (!stl || euler)
            text += std::to_string(stl ? weldedPoints : int(mesh.points.size())) + " vertices, ";
        text += std::to_string(mesh.TriangleCount()) + " triangles, V-E+F ";
        return text + (euler ? "= " + std::to_string(*euler) : "(key E)");
    }
    Mesh mesh;
    std::vector<vec3> cloud;  // a point cloud's points (then the mesh is empty)
    VertexArray cloudVao;
    Buffer cloudVbo;
    Program cloudProgram;
    bool big = false, stl = false;
    int frames = 0, weldedPoints = 0;
    std::optional<int> euler;  // found before the first frame for a small mesh, later for a big one
    Camera camera{1, 1, vec3(15, -30, 0), vec3(0, 0, -5), 30};
};

}  // namespace

int View(const Args &args) {
    Options o(args, {"--texture", "--out", "--size", "--samples"}, {"--faceted"});
    if (!o.error.empty()) {
        std::fprintf(stderr, "abinitio view: %s (see 'abinitio view --help')\n", o.error.c_str());
        return 2;
    }
    if (o.help) {
        PrintHelp(
            "usage: abinitio view FILE.obj|FILE.stl [--texture IMAGE] [--faceted] [--out FILE.png] [--size "
            "WxH]\n"
            "                     [--samples N]\n"
            "  shows a mesh in a window (drag: rotate, shift-drag: move, wheel: dolly, F: faceted,\n"
            "  C: back-face culling, E: V-E+F), or with --out renders it headless to a PNG\n"
            "  (default 512x512).\n"
            "  --samples N: multisampling, 0 for none; the default is 4 up to 200000 triangles and 0 above\n"
            "  (4x costs about a second per million triangles here). In a window any N > 0 gives its 4.\n"
            "  V-E+F of a mesh above 200000 triangles is found after the first frame (window) or on key E.");
        return 0;
    }
    if (o.positional.size() != 1) {
        std::fprintf(stderr, "abinitio view: needs exactly one mesh file (see 'abinitio view --help')\n");
        return 2;
    }
    int width = 512, height = 512, samples = -1;
    if (o.Has("--size") && !ParseSize(o.Get("--size"), width, height)) {
        std::fprintf(stderr, "abinitio view: %s\n", SizeError(o.Get("--size")).c_str());
        return 2;
    }
    if (o.Has("--samples") && !ParseSamples(o.Get("--samples"), samples)) {
        std::fprintf(stderr, "abinitio view: bad --samples '%s', expected a count from 0 to 64\n",
                     o.Get("--samples").c_str());
        return 2;
    }
    bool window = !o.Has("--out");
    if (window && !DisplayAvailable()) {
        std::fprintf(stderr, "abinitio view: no display (DISPLAY is not set); add --out FILE.png\n");
        return 1;
    }
    settings = {o.positional[0], o.Get("--texture"), o.Has("--faceted"), window};
    std::string error;
    bool read = false;
    {
        SlowStepNotice notice("reading " + settings.mesh);
        read = ReadForView(settings.mesh, settings.data, &error);
    }
    if (!read) {
        std::fprintf(stderr, "abinitio view: %s\n", error.c_str());
        return 1;
    }
    settings.samples = samples >= 0                                             ? samples
                       : TrianglesRead(settings.mesh, settings.data) > kBigMesh ? 0
                                                                                : 4;
    DemoInfo info{.id = "view", .chapter = 15, .section = "15.2", .title = "view " + settings.mesh};
    info.create = [] { return std::unique_ptr<Demo>(new MeshViewer); };
    if (window) {
        WindowOptions w;
        w.info = &info;
        w.width = width, w.height = height;
        return RunWindow(w);
    }
    RenderRequest r;
    r.info = &info;
    r.width = width, r.height = height;
    r.samples = settings.samples;
    RenderResult result;
    if (!RenderDemo(r, result, &error) || !WritePNG(o.Get("--out"), result.image, &error)) {
        std::fprintf(stderr, "abinitio view: %s\n", error.c_str());
        return 1;
    }
    return result.glErrors ? 1 : 0;
}

}  // namespace abinitio::tool
