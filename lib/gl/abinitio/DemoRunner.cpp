#include "abinitio/DemoRunner.h"

#include <GLFW/glfw3.h>  // key codes

namespace abinitio {

static GLuint defaultFramebuffer = 0;
GLuint DefaultFramebuffer() { return defaultFramebuffer; }
void SetDefaultFramebuffer(GLuint fbo) { defaultFramebuffer = fbo; }
void BindDefaultFramebuffer() { glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebuffer); }

bool DemoRunner::Start(const DemoInfo &info, const std::string &variant, int width, int height,
                       std::string *error) {
    Stop();
    if (!info.HasVariant(variant)) {
        if (error) *error = "demo '" + info.id + "' has no variant '" + variant + "'";
        return false;
    }
    information = &info;
    current = info.create();
    current->variant = variant;
    current->width = width > 0 ? width : 1;
    current->height = height > 0 ? height : 1;
    if (!current->Init()) {
        if (error) *error = info.id + ": " + (current->error.empty() ? "initialisation failed" : current->error);
        current.reset();
        return false;
    }
    current->Resize(current->width, current->height);
    return true;
}

void DemoRunner::Stop() {
    current.reset();
    information = nullptr;
}

void DemoRunner::Resize(int width, int height) {
    if (!current || width <= 0 || height <= 0) return;
    if (width == current->width && height == current->height) return;
    current->width = width;
    current->height = height;
    current->Resize(width, height);
}

void DemoRunner::Display(double time) {
    if (!current) return;
    current->now = time;
    BindDefaultFramebuffer();
    glViewport(0, 0, current->width, current->height);
    current->Display(time);
}

void DemoRunner::Dispatch(const Event &e) {
    if (!current) return;
    current->now = e.time;
    switch (e.type) {
        case EventType::Down: current->MouseButton(e.x, e.y, e.button, true, e.mods); break;
        case EventType::Up: current->MouseButton(e.x, e.y, e.button, false, e.mods); break;
        case EventType::Move: current->MouseMove(e.x, e.y, e.mods); break;
        case EventType::Wheel: current->MouseWheel(e.spin, e.mods); break;
        case EventType::Key:
            if (e.key == GLFW_KEY_TAB && !information->variants.empty())
                StepVariant(e.mods & ModShift ? -1 : 1);
            else
                current->Key(e.key, e.mods);
            break;
    }
}

bool DemoRunner::SetVariant(const std::string &name) {
    if (!current || !information->HasVariant(name)) return false;
    current->variant = name;
    current->VariantChanged();
    return true;
}

void DemoRunner::StepVariant(int direction) {
    if (!current) return;
    const auto &variants = information->variants;
    int n = int(variants.size()) + 1, index = 0;  // index 0 is the default
    for (int i = 0; i < int(variants.size()); i++)
        if (variants[i].name == current->variant) index = i + 1;
    index = ((index + direction) % n + n) % n;
    SetVariant(index == 0 ? "" : variants[index - 1].name);
}

std::string DemoRunner::Name() const {
    if (!current) return "";
    return information->id + (current->variant.empty() ? "" : ":" + current->variant);
}

}  // namespace abinitio
