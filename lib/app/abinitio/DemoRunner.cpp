#include "abinitio/DemoRunner.h"

#include "abinitio/Draw.h"

namespace abinitio {

// Returns the context to OpenGL's defaults for the state demos commonly change, so one demo's
// settings (depth test, culling, blending...) never leak into the next one on the same context.
static void ResetGLState() {
    glUseProgram(0);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    for (GLenum cap : {GL_DEPTH_TEST, GL_CULL_FACE, GL_BLEND, GL_SCISSOR_TEST, GL_STENCIL_TEST,
                       GL_LINE_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_PROGRAM_POINT_SIZE})
        glDisable(cap);
    glEnable(GL_MULTISAMPLE);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glBlendFunc(GL_ONE, GL_ZERO);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glLineWidth(1);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1);
}

bool DemoRunner::Start(const DemoInfo &info, const std::string &variant, int width, int height,
                       std::string *error) {
    Stop();
    if (!info.HasVariant(variant)) {
        if (error) *error = "demo '" + info.id + "' has no variant '" + variant + "'";
        return false;
    }
    information = &info;
    if (info.profile == Profile::Core) ResetGLState();
    current = info.create();
    current->variant = variant;
    current->info = &info;
    current->width = width > 0 ? width : 1;
    current->height = height > 0 ? height : 1;
    SetDrawViewport(current->width, current->height);  // Draw's screen maths must not query GL_VIEWPORT
    if (!current->Init()) {
        if (error) *error = current->error.empty() ? "initialisation failed" : current->error;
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
    SetDrawViewport(width, height);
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
        case EventType::Down:
            current->MouseButton(e.x, e.y, e.button, true, e.mods);
            break;
        case EventType::Up:
            current->MouseButton(e.x, e.y, e.button, false, e.mods);
            break;
        case EventType::Move:
            current->MouseMove(e.x, e.y, e.mods);
            break;
        case EventType::Wheel:
            current->MouseWheel(e.spin, e.mods);
            break;
        case EventType::Key:
            if (e.key == Key::Tab && !information->variants.empty())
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
