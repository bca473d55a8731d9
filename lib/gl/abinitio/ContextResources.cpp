#include "abinitio/ContextResources.h"

namespace abinitio {

namespace {
ContextResources *current = nullptr;
}  // namespace

// Slots are freed last-made first, so a later slot may still use an earlier one.
ContextResources::~ContextResources() {
    while (!slots.empty()) slots.pop_back();
    if (current == this) current = nullptr;
}

size_t ContextResources::NextSlotId() {
    static size_t next = 0;
    return next++;
}

ContextResources &CurrentResources() {
    if (current) return *current;
    // Never freed: at exit the program's own context may be gone, and GL names cannot be deleted then.
    static auto *fallback = new ContextResources;
    return *fallback;
}

bool ContextIsCurrent() { return current || glGetString(GL_VERSION); }

void SetCurrentResources(ContextResources *resources) { current = resources; }

GLuint DefaultFramebuffer() { return CurrentResources().defaultFramebuffer; }

void SetDefaultFramebuffer(GLuint framebuffer) { CurrentResources().defaultFramebuffer = framebuffer; }

void BindDefaultFramebuffer() { glBindFramebuffer(GL_FRAMEBUFFER, DefaultFramebuffer()); }

}  // namespace abinitio
