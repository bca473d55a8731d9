// WebMain.cpp: the third app backend, beside the window (GLFW) and the headless one (EGL): every
// demo in one WebAssembly program, drawn into the page's canvas with WebGL2 through emscripten's
// GLFW port. The page (web/demo.html) passes the arguments:
//   ID [--variant V] [--time T] [--events SCRIPT] [--size WxH]
// With --time the clock is fixed and --events plays before the first frame, as `abinitio render`
// does, so that the tests can compare the canvas with the headless render of the same demo.
#include <GLFW/glfw3.h>
#include <emscripten.h>
#include <emscripten/html5.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "abinitio/Assets.h"
#include "abinitio/Clock.h"
#include "abinitio/ContextResources.h"
#include "abinitio/DebugText.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/Events.h"

namespace abinitio {

namespace {

struct WebApp {
    GLFWwindow *window = nullptr;
    ContextResources resources;
    DemoRunner runner;
    Clock clock;
    std::vector<const DemoInfo *> demos;  // those the browser can run, in book order
    size_t index = 0;
    std::string failure;  // why the current demo is not running ("" when it runs)
    bool showHelp = false, redraw = true;
    long pending = -1;  // demo to switch to after the callbacks
    std::unique_ptr<DebugText> helpWriter;
    int frames = 0;
};

WebApp *app = nullptr;

// Why a demo cannot run in WebGL2, from its registration, or "" if it can. The book's chapter 19
// is tessellation shaders and chapter 20 geometry shaders; neither stage is in WebGL2.
std::string WebUnsupported(const DemoInfo &info) {
    if (info.profile == Profile::Compatibility)
        return "it needs OpenGL's compatibility profile (the fixed-function pipeline), which WebGL2 does not "
               "have";
    if (info.chapter == 19) return "tessellation shaders are not in WebGL2";
    if (info.chapter == 20) return "geometry shaders are not in WebGL2";
    return "";
}

// The page's text below the canvas: the demo's help (keys, variants) or why it does not run.
void ShowInPage(const std::string &id, const std::string &text, bool failed) {
    // (clang-format would split JavaScript's ===)
    // clang-format off
    EM_ASM({ if (typeof abinitioShow === 'function') abinitioShow(UTF8ToString($0), UTF8ToString($1), $2); },
           id.c_str(), text.c_str(), failed ? 1 : 0);
    // clang-format on
}

// The help the H key shows (as the window's, with the browser's app keys).
std::string HelpText(const DemoInfo &info) {
    std::string text = info.id + " - " + info.title + " (book section " + info.section + ")\n";
    if (!info.keys.empty()) text += "  keys: " + info.keys + "\n";
    if (!info.variants.empty()) text += "  variants (Tab; with shift, backwards):\n";
    for (const Variant &v : info.variants) text += "    " + v.name + ": " + v.description + "\n";
    return text + "  app: PageUp/PageDown: other demo, H: help\n";
}

// Starts demos[index] (the context is current); a failure leaves a dark canvas and says why.
void StartDemo(size_t index, const std::string &variant) {
    app->runner.Stop();
    app->index = index;
    app->redraw = true;
    const DemoInfo &info = *app->demos[index];
    int fw, fh;
    glfwGetFramebufferSize(app->window, &fw, &fh);
    std::string error;
    app->failure.clear();
    if (!app->runner.Start(info, variant, fw, fh, &error))
        app->failure = info.id + " could not start: " + error;
    if (!app->clock.IsFixed()) app->clock.Reset();
    ShowInPage(info.id, app->failure.empty() ? HelpText(info) : app->failure, !app->failure.empty());
    if (!app->failure.empty()) std::fprintf(stderr, "abinitio: %s\n", app->failure.c_str());
    EM_ASM({ document.title = 'abinitio: ' + UTF8ToString($0); }, info.id.c_str());
}

Event MakeEvent(EventType type) {
    Event e;
    e.type = type;
    e.time = app->clock.Now();
    double cx, cy;
    int ww, wh, fw, fh;
    glfwGetCursorPos(app->window, &cx, &cy);
    glfwGetWindowSize(app->window, &ww, &wh);
    glfwGetFramebufferSize(app->window, &fw, &fh);
    CursorToFramebuffer(cx, cy, ww, wh, fw, fh, e.x, e.y);
    if (glfwGetKey(app->window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS) e.mods |= ModShift;
    if (glfwGetKey(app->window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS) e.mods |= ModControl;
    return e;
}

// The app's keys (other demo, help) first, as in the window; the rest go to the demo.
void HandleKey(int key, int mods) {
    size_t n = app->demos.size();
    app->redraw = true;
    switch (key) {
        case GLFW_KEY_PAGE_DOWN:
            app->pending = long((app->index + 1) % n);
            return;
        case GLFW_KEY_PAGE_UP:
            app->pending = long((app->index + n - 1) % n);
            return;
        case GLFW_KEY_H:
            app->showHelp = !app->showHelp;
            return;
    }
    Event e = MakeEvent(EventType::Key);
    e.key = key;
    e.mods = mods;
    app->runner.Dispatch(e);
}

void OnKey(GLFWwindow *, int key, int, int action, int mods) {
    if (action == GLFW_PRESS ||
        (action == GLFW_REPEAT && key != GLFW_KEY_H && key != GLFW_KEY_PAGE_DOWN && key != GLFW_KEY_PAGE_UP))
        HandleKey(key, mods);
}

void OnMouseButton(GLFWwindow *, int button, int action, int mods) {
    app->redraw = true;
    Event e = MakeEvent(action == GLFW_PRESS ? EventType::Down : EventType::Up);
    e.button = button;
    e.mods = mods;
    app->runner.Dispatch(e);
}

void OnCursor(GLFWwindow *, double, double) {
    app->redraw = true;
    app->runner.Dispatch(MakeEvent(EventType::Move));
}

void OnScroll(GLFWwindow *, double, double dy) {
    app->redraw = true;
    Event e = MakeEvent(EventType::Wheel);
    e.spin = float(dy > 0 ? 1 : dy < 0 ? -1 : 0);  // browsers give pixels, not notches
    app->runner.Dispatch(e);
}

// The help text and the demo's status line over the picture, as the window draws them.
void DrawOverlay(int width, int height) {
    std::string status = app->runner.demo() ? app->runner.demo()->Status() : app->failure;
    if (!app->showHelp && status.empty()) return;
    if (!app->helpWriter) app->helpWriter = std::make_unique<DebugText>();
    app->helpWriter->DrawOverlay(
        app->showHelp && app->runner.info() ? HelpText(*app->runner.info()) : std::string(), status, width,
        height);
}

// One frame, from the browser's requestAnimationFrame: a still demo is drawn only after a change
// (the canvas keeps its picture), an animated one every frame.
void Frame() {
    if (app->pending >= 0) {
        StartDemo(size_t(app->pending), "");
        app->pending = -1;
    }
    int fw, fh;
    glfwGetFramebufferSize(app->window, &fw, &fh);
    bool animating = app->runner.Animating() && !app->clock.IsFixed();
    if (fw <= 0 || fh <= 0 || !(animating || app->redraw)) return;
    app->redraw = false;
    app->runner.Resize(fw, fh);
    if (!app->runner.demo()) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fw, fh);
        glClearColor(.15f, .15f, .18f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    app->runner.Display(app->clock.Now());
    DrawOverlay(fw, fh);
    if (++app->frames == 1) EM_ASM({ document.body.setAttribute('data-drawn', '1'); });
}

int Usage(const std::string &why) {
    std::fprintf(stderr,
                 "abinitio (web): %s\nusage: ID [--variant V] [--time T] [--events SCRIPT] [--size WxH]\n",
                 why.c_str());
    return 2;
}

}  // namespace

}  // namespace abinitio

using namespace abinitio;

int main(int argc, char **argv) {
    static WebApp state;
    app = &state;
    AddAssetRoot("/assets");
    if (argc == 2 && std::string(argv[1]) == "--list") {  // for web.sh's pages: what runs here, and why not
        for (const DemoInfo &d : Demos()) {
            std::string variants;
            for (const Variant &v : d.variants)
                variants += (variants.empty() ? "" : "|") + v.name + "=" + v.description;
            std::printf("%s\t%d\t%s\t%s\t%s\t%s\n", d.id.c_str(), d.chapter, d.section.c_str(),
                        d.title.c_str(), variants.c_str(), WebUnsupported(d).c_str());
        }
        return 0;
    }
    std::string id, variant, events;
    int width = 512, height = 512;
    double time = -1;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        bool more = i + 1 < argc;
        if (a == "--variant" && more) {
            variant = argv[++i];
        } else if (a == "--time" && more) {
            time = std::atof(argv[++i]);
        } else if (a == "--events" && more) {
            events = argv[++i];
        } else if (a == "--size" && more) {
            if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 16 || height < 16 ||
                width > 8192 || height > 8192)
                return Usage(std::string("bad --size '") + argv[i] + "'");
        } else if (a[0] != '-' && id.empty()) {
            id = a;
        } else {
            return Usage("unknown argument '" + a + "'");
        }
    }
    for (const DemoInfo &info : Demos())
        if (WebUnsupported(info).empty()) state.demos.push_back(&info);
    const DemoInfo *info = id.empty() ? state.demos.front() : FindDemo(id);
    if (!info) return Usage("unknown demo '" + id + "'");
    if (std::string why = WebUnsupported(*info); !why.empty()) {
        ShowInPage(info->id, info->id + " cannot run in the browser: " + why, true);
        return 1;
    }
    if (!info->HasVariant(variant)) return Usage("demo '" + id + "' has no variant '" + variant + "'");
    std::vector<Event> script;
    std::string error;
    if (!events.empty() && !ParseEvents(events, script, &error)) return Usage("bad --events: " + error);
    if (time >= 0) state.clock.Fix(time);

    if (!glfwInit()) {
        ShowInPage(info->id, "cannot start GLFW", true);
        return 1;
    }
    glfwWindowHint(GLFW_SAMPLES, 4);  // the canvas's antialias, as the desktop's 4x multisampling
    state.window = glfwCreateWindow(width, height, "abinitio", nullptr, nullptr);
    if (!state.window) {
        ShowInPage(info->id, "this browser gives no WebGL2 context", true);
        return 1;
    }
    glfwMakeContextCurrent(state.window);
    SetCurrentResources(&state.resources);
    glfwSetKeyCallback(state.window, OnKey);
    glfwSetMouseButtonCallback(state.window, OnMouseButton);
    glfwSetCursorPosCallback(state.window, OnCursor);
    glfwSetScrollCallback(state.window, OnScroll);
    size_t index = 0;
    while (index < state.demos.size() && state.demos[index] != info) index++;
    StartDemo(index, variant);
    // The script plays as `abinitio render` plays it: a frame before each event (events within 1 ms
    // of the last frame arrive together), then the frame at the fixed time.
    if (state.runner.demo() && !script.empty()) {
        bool drawn = false;
        double frameTime = 0, until = time >= 0 ? time : 1e30;
        for (const Event &e : script) {
            if (e.time > until) break;
            if (!drawn || e.time - frameTime >= 0.001) {
                state.runner.Display(e.time);
                drawn = true, frameTime = e.time;
            }
            state.runner.Dispatch(e);
        }
    }
    emscripten_set_main_loop(Frame, 0, false);
    return 0;
}
