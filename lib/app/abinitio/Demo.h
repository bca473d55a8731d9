// Demo.h: the one interface every demo implements, and the registry that lists them.
// The app (window or headless) owns the loop and calls these; a demo never opens a window.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "abinitio/Events.h"
#include "abinitio/GLXtras.h"

namespace abinitio {

struct DemoInfo;

// A demo: callbacks the app calls with a current GL context. Sizes and mouse positions are
// framebuffer pixels, origin at the lower left, whatever the window's content scale.
class Demo {
public:
    virtual ~Demo() = default;
    // Builds shaders and buffers; return false with Fail("why") if the demo cannot run here.
    virtual bool Init() { return true; }
    // The framebuffer changed size (never called with a zero size).
    virtual void Resize(int width, int height) {}
    // Draws one frame at time seconds since the demo started; the viewport is already the whole framebuffer.
    virtual void Display(double time) = 0;
    virtual void MouseButton(float x, float y, int button, bool down, int mods) {}
    virtual void MouseMove(float x, float y, int mods) {}
    virtual void MouseWheel(float spin, int mods) {}
    // A key was pressed (or repeats); key is a Key code ('A'..'Z', '0'..'9', '=', Key::Up, ...).
    virtual void Key(int key, int mods) {}
    // The variant changed while running (Variant() already holds the new one).
    virtual void VariantChanged() {}
    // For a demo registered with animates = true: whether its picture changes with time just now
    // (false while paused, or in a still variant), so that an idle window can stop redrawing.
    virtual bool Animating() const { return true; }
    // While the window waits on a still picture it calls this now and then (twice a second):
    // true if the picture changed without an event (e.g. a watched shader file was saved).
    virtual bool Refresh(double time) { return false; }
    // A short line for the title bar (e.g. a shader error); empty for none.
    virtual std::string Status() const { return status; }

    // What the app keeps current for the demo.
    double Now() const { return now; }
    int Width() const { return width; }
    int Height() const { return height; }
    const std::string &Variant() const { return variant; }
    // Whether the current variant is name. name must be one the demo registers ("" for the
    // default): a misspelt name would silently never run, so it stops the program, naming both.
    bool VariantIs(const std::string &name) const;
    const std::string &Error() const { return error; }

protected:
    // Records why Init failed and returns false, for `return Fail("...")`.
    bool Fail(const std::string &why) {
        error = why;
        return false;
    }
    std::string status;

private:
    friend class DemoRunner;
    double now = 0;
    int width = 0, height = 0;
    std::string variant, error;
    const DemoInfo *info = nullptr;  // set by the runner; VariantIs checks names against it
};

enum class Profile { Core, Compatibility };

// One variant of a demo (a bonus or exercise), selected by --variant or by Tab at run time.
struct Variant {
    std::string name, description;
};

// What the registry knows of a demo.
struct DemoInfo {
    std::string id;  // short name used on the command line, e.g. "chessboard"
    int chapter = 0;
    std::string section;  // book section, e.g. "2.4"
    std::string title;
    std::string keys;  // help text: keys and mouse actions
    std::vector<Variant> variants;
    Profile profile = Profile::Core;
    bool machineDependent = false;  // shows the driver's own strings: no golden image
    bool animates = false;          // the picture changes with time (else redrawn only on events)
    std::function<std::unique_ptr<Demo>()> create;
    bool HasVariant(const std::string &name) const;
};

// All registered demos, in book order (chapter, then section, then id).
const std::vector<DemoInfo> &Demos();
// The demo with this id, or nullptr.
const DemoInfo *FindDemo(const std::string &id);

// Registers a demo at static-initialisation time; see ABINITIO_DEMO.
struct DemoRegistrar {
    explicit DemoRegistrar(DemoInfo info);
};

// Registers demo class T under info; put it at the end of the demo's file.
#define ABINITIO_DEMO(T, ...)                                                  \
    static ::abinitio::DemoRegistrar abinitio_registrar_##T([] {               \
        ::abinitio::DemoInfo info = __VA_ARGS__;                               \
        info.create = [] { return std::unique_ptr<::abinitio::Demo>(new T); }; \
        return info;                                                           \
    }())

}  // namespace abinitio
