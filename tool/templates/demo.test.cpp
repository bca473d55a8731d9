// test.cpp: renders the demo '@ID@' headless at 128x128, t = 1 s (as `@PROJECT@ render @ID@ --out
// F.png --size 128x128 --time 1` does) and checks pixels of the picture. Exit code 0: passed,
// 1: failed, 77: skipped (no OpenGL on this machine). Change a probe when you change the picture.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "abinitio/Headless.h"

namespace {

// A pixel (from the lower left) and its colour: the same within 24 a channel, or (same = false)
// anything but that colour.
struct Probe {
    int x, y, r, g, b;
    bool same;
    const char *what;
};
const std::vector<Probe> probes = {
@PROBES@
};

}  // namespace

int main() {
    std::string error;
    if (!abinitio::MakeHeadlessContextCurrent(abinitio::Profile::Core, &error)) {
        std::printf("skipped: no OpenGL here (%s)\n", error.c_str());
        return 77;
    }
    abinitio::RenderRequest request;
    request.id = "@ID@";
    request.width = request.height = 128;
    request.time = 1;
    abinitio::RenderResult result;
    if (!abinitio::RenderDemo(request, result, &error)) {
        std::printf("FAIL: %s: %s\n", request.id.c_str(), error.c_str());
        return 1;
    }
    int failures = result.glErrors > 0;
    if (result.glErrors) std::printf("FAIL: %d GL errors while rendering\n", result.glErrors);
    for (const Probe &p : probes) {
        const uint8_t *c = result.image.At(p.x, p.y);
        bool close = std::abs(c[0] - p.r) <= 24 && std::abs(c[1] - p.g) <= 24 && std::abs(c[2] - p.b) <= 24;
        bool ok = close == p.same;
        failures += !ok;
        std::printf("%s: %s: pixel (%d, %d) is (%d, %d, %d), expected %s(%d, %d, %d)\n", ok ? "ok" : "FAIL",
                    p.what, p.x, p.y, c[0], c[1], c[2], p.same ? "" : "anything but ", p.r, p.g, p.b);
    }
    return failures ? 1 : 0;
}
