// ContextResources.h: what belongs to one OpenGL context — the library's own programs and fonts
// (Draw, Text), the cache of uniform and attribute locations, and the framebuffer a demo means
// when it says "the screen". GL objects are not shared between contexts, so none of this may be a
// process-wide global. The app (window or headless) owns one object per context and makes it
// current with its context; a program that makes its own single context (the book's programs) gets
// a fallback set, created on first use.
#pragma once
#include <memory>
#include <vector>

#include "abinitio/GLXtras.h"

namespace abinitio {

class ContextResources {
public:
    ContextResources() = default;
    ContextResources(const ContextResources &) = delete;
    ContextResources &operator=(const ContextResources &) = delete;
    // Frees every slot; its context must be current (the owner destroys this before the context).
    ~ContextResources();

    // The slot of type T, default-constructed on first use (e.g. Draw's programs, Text's fonts).
    template <class T>
    T &Get() {
        static const size_t id = NextSlotId();
        if (slots.size() <= id) slots.resize(id + 1);
        if (!slots[id]) slots[id] = std::make_unique<Holder<T>>();
        return static_cast<Holder<T> &>(*slots[id]).value;
    }

    // The framebuffer a demo draws into as "the screen": 0 in a window, the offscreen one headless.
    GLuint defaultFramebuffer = 0;

private:
    struct Slot {
        virtual ~Slot() = default;
    };
    template <class T>
    struct Holder : Slot {
        T value;
    };
    static size_t NextSlotId();
    std::vector<std::unique_ptr<Slot>> slots;
};

// The resources of the current context: the ones the app made current, else the fallback set.
ContextResources &CurrentResources();
// Whether a context is current: one the app made current, else whatever GL answers.
bool ContextIsCurrent();
// Called by the app with its context current (nullptr when it releases the context).
void SetCurrentResources(ContextResources *resources);

// The framebuffer demos draw into when they mean "the screen", in the window and headless alike.
GLuint DefaultFramebuffer();
// Sets it for the current context (the headless app, or a test rendering into its own target).
void SetDefaultFramebuffer(GLuint framebuffer);
// Binds DefaultFramebuffer() for drawing, e.g. after rendering into a demo's own framebuffer.
void BindDefaultFramebuffer();

}  // namespace abinitio
