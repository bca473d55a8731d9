// Headless.h: OpenGL without a display — an EGL surfaceless context (Mesa llvmpipe, NVIDIA EGL)
// rendering into a RenderTarget — and RenderDemo, which drives a demo through an events script to a picture.
#pragma once
#include <string>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/Events.h"
#include "abinitio/Image.h"
#include "abinitio/RenderTarget.h"

namespace abinitio {

// Makes the process-wide headless context of this profile current, creating it on first use
// (4.5, falling back to 4.3 and 4.1). False with *error if the machine has no usable OpenGL.
bool MakeHeadlessContextCurrent(Profile profile, std::string *error);
// Destroys the headless contexts (optional; they also go at exit).
void ReleaseHeadlessContexts();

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
