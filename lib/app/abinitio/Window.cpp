#include "abinitio/Window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>
#include <utility>

#include "abinitio/Clock.h"
#include "abinitio/ContextResources.h"
#include "abinitio/DebugText.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/Draw.h"
#include "abinitio/Image.h"
#include "abinitio/Text.h"

namespace abinitio {

// Demos get GLFW's key codes unchanged: the Key names (Events.h) must be GLFW's values.
static_assert(Key::Space == GLFW_KEY_SPACE && Key::Escape == GLFW_KEY_ESCAPE &&
              Key::Enter == GLFW_KEY_ENTER && Key::Tab == GLFW_KEY_TAB &&
              Key::Backspace == GLFW_KEY_BACKSPACE && Key::Delete == GLFW_KEY_DELETE &&
              Key::Right == GLFW_KEY_RIGHT && Key::Left == GLFW_KEY_LEFT && Key::Down == GLFW_KEY_DOWN &&
              Key::Up == GLFW_KEY_UP && Key::PageUp == GLFW_KEY_PAGE_UP &&
              Key::PageDown == GLFW_KEY_PAGE_DOWN && Key::Home == GLFW_KEY_HOME && Key::End == GLFW_KEY_END &&
              Key::F1 == GLFW_KEY_F1 && Key::F12 == GLFW_KEY_F12 &&
              Key::KeypadSubtract == GLFW_KEY_KP_SUBTRACT && Key::KeypadAdd == GLFW_KEY_KP_ADD &&
              Key::LeftShift == GLFW_KEY_LEFT_SHIFT && Key::LeftControl == GLFW_KEY_LEFT_CONTROL &&
              Key::RightShift == GLFW_KEY_RIGHT_SHIFT && Key::RightControl == GLFW_KEY_RIGHT_CONTROL);
static_assert(ModShift == GLFW_MOD_SHIFT && ModControl == GLFW_MOD_CONTROL && ModAlt == GLFW_MOD_ALT);
static_assert(MouseLeft == GLFW_MOUSE_BUTTON_LEFT && MouseRight == GLFW_MOUSE_BUTTON_RIGHT &&
              MouseMiddle == GLFW_MOUSE_BUTTON_MIDDLE);

namespace {

// One window per GL profile, made when first needed; switching profiles hides one and shows the
// other (never destroys a window mid-run, so no callback or GL resource outlives its window).
struct App {
    GLFWwindow *windows[2] = {nullptr, nullptr};     // indexed by Profile
    std::unique_ptr<ContextResources> resources[2];  // each window's context's, current with it
    GLFWwindow *window = nullptr;                    // the one showing
    Profile profile = Profile::Core;
    DemoRunner runner;
    Clock clock;
    size_t index = 0;
    int screenshots = 0;
    std::string lastTitle;
    bool showHelp = false;
    long pending = -1;                      // demo to switch to once GLFW's callbacks have returned
    std::unique_ptr<DebugText> helpWriter;  // core-profile window only; GL objects are per context
    int swapInterval = 1;
    std::vector<DemoInfo> demos;  // what PageUp/PageDown step through: the registry, or one custom demo
    std::string failure;          // why the current demo could not start ("" when it runs)
    bool redraw = true;           // something changed (an event, a resize, another demo): draw again
};

App *app = nullptr;
void InstallCallbacks(GLFWwindow *w);

void GlfwError(int code, const char *description) {
    std::fprintf(stderr, "GLFW error 0x%x: %s\n", code, description);
}

// Makes the window's context current, and with it the library's resources for that context.
void MakeCurrent(Profile profile) {
    glfwMakeContextCurrent(app->windows[int(profile)]);
    SetCurrentResources(app->resources[int(profile)].get());
}

// Deletes what the library keeps per context (overlay text, Draw's and Text's programs) while that
// window's context is current, then the window.
void CloseWindow(Profile profile) {
    GLFWwindow *&w = app->windows[int(profile)];
    if (!w) return;
    MakeCurrent(profile);
    if (profile == Profile::Core) app->helpWriter.reset();
    app->resources[int(profile)].reset();
    SetCurrentResources(nullptr);
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(w);
    w = nullptr;
}

// Opens a window with a context of the profile: core 4.5 forward-compatible, else 4.1, else 3.3.
GLFWwindow *OpenWindow(Profile profile, int width, int height) {
    struct Version {
        int major, minor;
    } versions[] = {{4, 5}, {4, 1}, {3, 3}};
    for (Version v : versions) {
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, v.major);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, v.minor);
        glfwWindowHint(GLFW_SAMPLES, 4);
        if (profile == Profile::Core) {
            glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
            glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        } else {
            glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_COMPAT_PROFILE);
        }
        if (GLFWwindow *w = glfwCreateWindow(width, height, "abinitio", nullptr, nullptr)) return w;
    }
    return nullptr;
}

// The cursor in framebuffer pixels, y up.
void CursorPosition(GLFWwindow *w, float &x, float &y) {
    double cx, cy;
    int ww, wh, fw, fh;
    glfwGetCursorPos(w, &cx, &cy);
    glfwGetWindowSize(w, &ww, &wh);
    glfwGetFramebufferSize(w, &fw, &fh);
    CursorToFramebuffer(cx, cy, ww, wh, fw, fh, x, y);
}

int Mods(GLFWwindow *w) {
    int mods = 0;
    if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
        mods |= ModShift;
    if (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
        glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS)
        mods |= ModControl;
    return mods;
}

}  // namespace

const char *const kAppKeys = "PageUp/PageDown or arrows: other demo, F12: screenshot, H: help, Esc: quit";

std::string HelpText(const DemoInfo &info) {
    std::string text = info.id + " - " + info.title + " (book section " + info.section + ")\n";
    if (!info.keys.empty()) text += "  keys: " + info.keys + "\n";
    // Tab is listed here, once, because only a demo with variants has a use for it.
    if (!info.variants.empty()) text += "  variants (Tab; with shift, backwards):\n";
    for (const Variant &v : info.variants) text += "    " + v.name + ": " + v.description + "\n";
    return text + "  app: " + kAppKeys + "\n";
}

namespace {

// The current demo's help, or "" before one has started.
std::string CurrentHelpText() { return app->runner.info() ? HelpText(*app->runner.info()) : ""; }

void PrintHelp() {
    std::printf("\n%s", CurrentHelpText().c_str());
    std::fflush(stdout);
}

// Draws the help text (when asked for) and the demo's status line (e.g. a shader error) over the
// demo, each with a dark shadow so it reads on any background.
void DrawOverlay(int width, int height) {
    std::string status = app->runner.demo() ? app->runner.demo()->Status() : app->failure;
    if (!app->showHelp && status.empty()) return;
    if (!app->helpWriter) app->helpWriter = std::make_unique<DebugText>();
    app->helpWriter->DrawOverlay(app->showHelp ? CurrentHelpText() : std::string(), status, width, height);
}

// Shows the window for a profile, opening it at the current window's size and place if needed, and
// makes its context current; false if no such window can be opened.
bool ShowWindowFor(Profile profile, int width, int height) {
    GLFWwindow *&w = app->windows[int(profile)];
    GLFWwindow *previous = app->window;
    if (!w) {
        if (previous) glfwGetWindowSize(previous, &width, &height);
        if (!(w = OpenWindow(profile, width, height))) return false;
        app->resources[int(profile)] = std::make_unique<ContextResources>();
        MakeCurrent(profile);
        glfwSwapInterval(app->swapInterval);
        EnableDebugOutput();
        InstallCallbacks(w);
    }
    if (previous && previous != w) {
        int x, y, ww, wh;
        glfwGetWindowPos(previous, &x, &y);
        glfwGetWindowSize(previous, &ww, &wh);
        glfwSetWindowPos(w, x, y);
        glfwSetWindowSize(w, ww, wh);
        glfwHideWindow(previous);
        glfwShowWindow(w);
    }
    app->window = w;
    app->profile = profile;
    app->lastTitle.clear();
    MakeCurrent(profile);
    return true;
}

// Starts the demo at index in the window of the profile it needs.
bool StartDemo(size_t index, const std::string &variant) {
    const DemoInfo &info = app->demos[index];
    app->runner.Stop();  // in the old demo's context, which is still current
    if (!ShowWindowFor(info.profile, 800, 800)) {
        std::fprintf(stderr, "abinitio: cannot open a window with an OpenGL %s context for %s\n",
                     info.profile == Profile::Core ? "core" : "compatibility", info.id.c_str());
        return false;
    }
    app->index = index;
    app->redraw = true;
    int fw, fh;
    glfwGetFramebufferSize(app->window, &fw, &fh);
    std::string error;
    app->failure.clear();
    if (!app->runner.Start(info, variant, fw, fh, &error)) {
        app->failure = info.id + " could not start: " + error;
        std::fprintf(stderr, "abinitio: %s\n", app->failure.c_str());
        return false;
    }
    if (!app->clock.IsFixed()) app->clock.Reset();
    PrintHelp();
    return true;
}

void Screenshot(const std::string &path) {
    int fw, fh;
    glfwGetFramebufferSize(app->window, &fw, &fh);
    Image image(fw, fh);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    std::string error;
    if (WritePNG(path, image, &error))
        std::printf("screenshot: %s\n", path.c_str());
    else
        std::fprintf(stderr, "abinitio: %s\n", error.c_str());
}

Event MakeEvent(EventType type) {
    Event e;
    e.type = type;
    e.time = app->clock.Now();
    CursorPosition(app->window, e.x, e.y);
    e.mods = Mods(app->window);
    return e;
}

// Handles a key press or repeat: the app's own keys first, the rest go to the demo.
void HandleKey(int key, int action, int mods) {
    size_t n = app->demos.size();
    // The app's own keys act once per press (a held PageUp must not race through demos); demos get repeats.
    for (int appKey : {GLFW_KEY_PAGE_DOWN, GLFW_KEY_RIGHT, GLFW_KEY_DOWN, GLFW_KEY_PAGE_UP, GLFW_KEY_LEFT,
                       GLFW_KEY_UP, GLFW_KEY_F12, GLFW_KEY_H})
        if (key == appKey && action == GLFW_REPEAT) return;
    switch (key) {
        case GLFW_KEY_ESCAPE:
            glfwSetWindowShouldClose(app->window, GLFW_TRUE);
            return;
        case GLFW_KEY_PAGE_DOWN:
        case GLFW_KEY_RIGHT:
        case GLFW_KEY_DOWN:
            app->pending = long((app->index + 1) % n);
            return;
        case GLFW_KEY_PAGE_UP:
        case GLFW_KEY_LEFT:
        case GLFW_KEY_UP:
            app->pending = long((app->index + n - 1) % n);
            return;
        case GLFW_KEY_F12:
            app->runner.Display(app->clock.Now());
            Screenshot("abinitio-" + app->runner.info()->id + "-" + std::to_string(++app->screenshots) +
                       ".png");
            return;
        case GLFW_KEY_H:
            app->showHelp = !app->showHelp;
            if (app->showHelp) PrintHelp();
            return;
    }
    Event e = MakeEvent(EventType::Key);
    e.key = key;
    e.mods = mods;
    app->runner.Dispatch(e);
}

void OnKey(GLFWwindow *w, int key, int scancode, int action, int mods) {
    app->redraw = true;
    if (action != GLFW_RELEASE) HandleKey(key, action, mods);
}

void OnMouseButton(GLFWwindow *w, int button, int action, int mods) {
    app->redraw = true;
    Event e = MakeEvent(action == GLFW_PRESS ? EventType::Down : EventType::Up);
    e.button = button;
    e.mods = mods;
    app->runner.Dispatch(e);
}

void OnCursor(GLFWwindow *w, double, double) {
    app->redraw = true;
    app->runner.Dispatch(MakeEvent(EventType::Move));
}

void OnScroll(GLFWwindow *w, double, double dy) {
    app->redraw = true;
    Event e = MakeEvent(EventType::Wheel);
    e.spin = float(dy);
    app->runner.Dispatch(e);
}

void OnFramebufferSize(GLFWwindow *w, int width, int height) {
    app->redraw = true;
    if (w == app->window) app->runner.Resize(width, height);
}

// The window system lost the window's picture (uncovered, restored): draw it again.
void OnRefresh(GLFWwindow *w) { app->redraw = true; }

void InstallCallbacks(GLFWwindow *w) {
    glfwSetKeyCallback(w, OnKey);
    glfwSetMouseButtonCallback(w, OnMouseButton);
    glfwSetCursorPosCallback(w, OnCursor);
    glfwSetScrollCallback(w, OnScroll);
    glfwSetFramebufferSizeCallback(w, OnFramebufferSize);
    glfwSetWindowRefreshCallback(w, OnRefresh);
}

// The display's refresh rate, the most frames per second worth drawing (60 if it does not say).
double DisplayRate() {
    GLFWmonitor *monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode *mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    return mode && mode->refreshRate >= 20 && mode->refreshRate <= 500 ? mode->refreshRate : 60;
}

// Holds an animated demo to the display's rate where nothing else does (no vsync, as under Xvfb):
// each frame waits until one period after the last; with vsync the swap has already waited.
class FrameLimiter {
public:
    explicit FrameLimiter(double rate)
        : period(std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(1 / rate))) {}
    void Wait() {
        next += period;
        Steady::time_point now = Steady::now();
        if (next < now) next = now;  // a late frame does not bank time for a burst of quick ones
        std::this_thread::sleep_until(next);
    }

private:
    using Steady = std::chrono::steady_clock;
    Steady::duration period;
    Steady::time_point next = Steady::now();
};

}  // namespace

bool DisplayAvailable() {
    const char *x = std::getenv("DISPLAY"), *wayland = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wayland && *wayland);
}

int RunWindow(const WindowOptions &options) {
    const auto &demos = Demos();
    size_t start = 0;
    if (!options.id.empty() && !options.info) {
        const DemoInfo *info = FindDemo(options.id);
        if (!info) {
            std::fprintf(stderr, "abinitio: unknown demo '%s' (abinitio list shows the ids)\n",
                         options.id.c_str());
            return 2;
        }
        if (!info->HasVariant(options.variant)) {
            std::fprintf(stderr, "abinitio: demo '%s' has no variant '%s'\n", options.id.c_str(),
                         options.variant.c_str());
            return 2;
        }
        start = size_t(info - demos.data());
    }
    glfwSetErrorCallback(GlfwError);
    if (!glfwInit()) {
        std::fprintf(
            stderr,
            "abinitio: cannot start GLFW (no display?); try 'abinitio render' or 'abinitio gallery'\n");
        return 1;
    }
    App state;
    app = &state;
    state.demos = options.info ? std::vector<DemoInfo>{*options.info} : Demos();
    if (options.info) start = 0;
    if (options.fixedTime >= 0) state.clock.Fix(options.fixedTime);
    state.swapInterval = options.frames > 0 ? 0 : 1;  // scripted runs need not wait for vsync
    int code = 0;
    if (!ShowWindowFor(state.demos[start].profile, options.width, options.height)) {
        std::fprintf(stderr, "abinitio: cannot open an OpenGL 4.1+ window\n");
        code = 1;
    } else if (!StartDemo(start, options.variant)) {
        code = 1;
    }
    // Scripted runs (--frames) draw every frame as fast as they can; otherwise a still picture is drawn
    // only when something changed, and an animated one at most at the display's rate.
    bool scripted = options.frames > 0;
    FrameLimiter limiter(DisplayRate());
    auto begin = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    };
    int drawn = 0;
    size_t nextEvent = 0;
    for (int frame = 1; code == 0 && !glfwWindowShouldClose(state.window); frame++) {
        int fw, fh;
        glfwGetFramebufferSize(state.window, &fw, &fh);
        bool eventsLeft = nextEvent < options.events.size();
        if (eventsLeft && options.events[nextEvent].time <= state.clock.Now()) {
            const Event &e = options.events[nextEvent++];  // one a frame, so each sees the last one's effect
            if (e.type == EventType::Key)
                HandleKey(e.key, GLFW_PRESS, e.mods);
            else
                state.runner.Dispatch(e);
            state.redraw = true;
        }
        bool animating = state.runner.Animating() && !state.clock.IsFixed();
        bool timeUp = options.seconds > 0 && elapsed() >= options.seconds;
        if (fw > 0 && fh > 0 && (scripted || animating || state.redraw || timeUp)) {
            // (minimised windows have a zero framebuffer: no drawing)
            state.redraw = false;
            state.runner.Resize(fw, fh);
            if (!state.runner.demo()) {  // the demo could not start: an empty window says so
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                glClearColor(.15f, .15f, .18f, 1);
                glClear(GL_COLOR_BUFFER_BIT);
            }
            state.runner.Display(state.clock.Now());
            if (state.profile == Profile::Core) DrawOverlay(fw, fh);
            drawn++;
            bool last = (scripted && frame >= options.frames) || timeUp;
            if (last && !options.screenshot.empty()) Screenshot(options.screenshot);
            glfwSwapBuffers(state.window);
            if (last) break;
            if (animating && !scripted) limiter.Wait();
        } else if (timeUp) {
            break;
        }
        std::string title = state.failure.empty()
                                ? "abinitio — " + state.runner.Name() + " — " +
                                      (state.runner.info() ? state.runner.info()->title : "")
                                : "abinitio — " + state.failure;
        if (state.runner.demo() && !state.runner.demo()->Status().empty())
            title += " — " + state.runner.demo()->Status();
        if (title != state.lastTitle) glfwSetWindowTitle(state.window, (state.lastTitle = title).c_str());
        if (scripted || animating || eventsLeft) {
            glfwPollEvents();
        } else {
            // A still picture: sleep until input, a resize or an exposure wakes the window, looking
            // twice a second whether the demo has changed by itself (a reloaded shader file).
            double wait = 0.5;
            if (options.seconds > 0) wait = std::min(wait, options.seconds - elapsed());
            if (wait > 0)
                glfwWaitEventsTimeout(wait);
            else
                glfwPollEvents();
            if (state.runner.demo() && state.runner.demo()->Refresh(state.clock.Now())) state.redraw = true;
        }
        // Switch demos here, outside GLFW's callbacks, which must not show, hide or destroy windows.
        // A demo that cannot start here (its message is printed) leaves an empty window; keep going.
        if (state.pending >= 0) StartDemo(size_t(std::exchange(state.pending, -1)), "");
    }
    if (options.seconds > 0) std::printf("frames: %d in %.2f s\n", drawn, elapsed());
    state.runner.Stop();
    for (Profile p : {Profile::Core, Profile::Compatibility}) CloseWindow(p);
    glfwTerminate();
    app = nullptr;
    return code;
}

}  // namespace abinitio
