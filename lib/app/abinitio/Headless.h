// Headless.h: OpenGL without a display — an EGL surfaceless context (Mesa llvmpipe, NVIDIA EGL)
// rendering into an FBO — and RenderDemo, which drives a demo through an events script to a picture.
#pragma once
#include <string>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/Events.h"
#include "abinitio/Image.h"

namespace abinitio {

// Makes the process-wide headless context of this profile current, creating it on first use
// (4.5, falling back to 4.3 and 4.1). False with *error if the machine has no usable OpenGL.
bool MakeHeadlessContextCurrent(Profile profile, std::string *error);
// Destroys the headless contexts (optional; they also go at exit).
void ReleaseHeadlessContexts();

// An offscreen colour+depth target, multisampled when samples > 0 (clamped to GL_MAX_SAMPLES).
class OffscreenTarget {
public:
    OffscreenTarget() = default;
    OffscreenTarget(const OffscreenTarget &) = delete;
    OffscreenTarget &operator=(const OffscreenTarget &) = delete;
    ~OffscreenTarget();
    // (Re)creates the target; false with *error if the framebuffer is incomplete.
    bool Create(int width, int height, int samples, std::string *error);
    // The framebuffer to draw into.
    GLuint DrawFramebuffer() const { return samples > 0 ? msaaFbo : fbo; }
    // Resolves multisampling and reads the picture back.
    Image Read() const;
    int Samples() const { return samples; }

private:
    void Destroy();
    int width = 0, height = 0, samples = 0;
    GLuint fbo = 0, color = 0, depth = 0, msaaFbo = 0, msaaColor = 0, msaaDepth = 0;
};

// What to render: a demo, its variant, the framebuffer size, the time and the events before it.
struct RenderRequest {
    std::string id, variant;
    int width = 512, height = 512;
    double time = 0;
    std::vector<Event> events;
    int samples = 4;
    const DemoInfo *info = nullptr;  // a demo outside the registry (e.g. the mesh viewer); id is then ignored
};

// The rendered picture, the demo's Status() line after the last frame, and the number of GL errors
// raised while making them.
struct RenderResult {
    Image image;
    std::string status;
    int glErrors = 0;
};

// Renders a demo headless: Init, a frame at each event time with the events delivered in order
// (events less than 1 ms after a frame share it, as in a 1000 Hz loop), then the frame at
// request.time. False with *error (unknown id or variant, no GL, failed Init).
bool RenderDemo(const RenderRequest &request, RenderResult &result, std::string *error);

}  // namespace abinitio
