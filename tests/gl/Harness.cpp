#include "Harness.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>

#include "abinitio/GLObjects.h"

namespace abinitio::test {

std::set<std::string> &ProbedDemos() {
    static std::set<std::string> ids;
    return ids;
}

Shown RenderWithStatus(const std::string &id, const std::string &variant, int width, int height, double time,
                       const std::string &events, int samples) {
    RenderRequest r;
    r.id = id, r.variant = variant, r.width = width, r.height = height, r.time = time, r.samples = samples;
    std::string error;
    if (!events.empty() && !ParseEvents(events, r.events, &error)) {
        ADD_FAILURE() << "bad events script: " << error;
        return {};
    }
    RenderResult result;
    if (!RenderDemo(r, result, &error)) {
        ADD_FAILURE() << "cannot render " << id << ":" << variant << ": " << error;
        return {};
    }
    EXPECT_EQ(result.glErrors, 0) << id << ":" << variant << " raised GL errors";
    return {result.image, result.status};
}

Image Render(const std::string &id, const std::string &variant, int width, int height, double time,
             const std::string &events) {
    return RenderWithStatus(id, variant, width, height, time, events).image;
}

testing::AssertionResult CleanCoreContext() {
    std::string error;
    if (!MakeHeadlessContextCurrent(Profile::Core, &error)) return testing::AssertionFailure() << error;
    EnableDebugOutput();
    while (glGetError() != GL_NO_ERROR) {
    }
    ResetGLErrorCount();
    return testing::AssertionSuccess();
}

Image DrawFullWindow(GLuint program, int width, int height) {
    std::string error;
    RenderTarget target;
    if (!target.Create(width, height, 0, &error)) {
        ADD_FAILURE() << error;
        return Image();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
    glViewport(0, 0, width, height);
    VertexArray vao;
    vao.Create();
    glUseProgram(program);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glFinish();
    Image image = target.Read();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

bool ProfileAvailable(Profile profile, std::string *why) {
    bool ok = MakeHeadlessContextCurrent(profile, why);
    std::string ignored;
    MakeHeadlessContextCurrent(Profile::Core, &ignored);  // tests expect the core context current
    return ok;
}

Rgb Pixel(const Image &image, int x, int y) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) {
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") outside " << image.width << "x" << image.height;
        return {-1000, -1000, -1000};
    }
    const uint8_t *p = image.At(x, y);
    return {p[0], p[1], p[2]};
}

int Distance(Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); }

bool Near(Rgb p, int r, int g, int b, int tolerance) {
    return std::abs(p.r - r) <= tolerance && std::abs(p.g - g) <= tolerance && std::abs(p.b - b) <= tolerance;
}

std::string DragScript(vec2 a, vec2 b, const std::string &mods, bool release, DragTiming timing) {
    auto event = [&](int i, const char *what, vec2 p) {
        return std::to_string(timing.start + timing.step * i) + " " + what + " " + std::to_string(p.x) + " " +
               std::to_string(p.y) + " " + mods + "; ";
    };
    std::string s = event(0, "down", a);
    for (int i = 1; i <= timing.moves; i++) s += event(i, "move", lerp(a, b, float(i) / timing.moves));
    return release ? s + event(timing.moves + 1, "up", b) : s;
}

double MeanDifference(const Image &a, const Image &b) {
    if (a.width != b.width || a.height != b.height || a.Empty()) return 255;
    double sum = 0;
    for (size_t i = 0; i < a.pixels.size(); i++) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    return sum / double(a.pixels.size());
}

std::string OutputDir() {
    const char *env = std::getenv("ABINITIO_TEST_OUTPUT");
    std::string dir = env && *env ? env : "test-output";
    mkdir(dir.c_str(), 0755);
    return dir;
}

std::string SharedDir() {
    std::string dir = std::string(ABINITIO_SOURCE_DIR) + "/../shared";
    struct stat s;
    return stat(dir.c_str(), &s) == 0 && S_ISDIR(s.st_mode) ? dir : "";
}

CallersPixelBuffer::CallersPixelBuffer(GLenum target) : target(target) {
    glGenBuffers(1, &buffer);
    glBindBuffer(target, buffer);
    glBufferData(target, 16, nullptr, target == GL_PIXEL_PACK_BUFFER ? GL_STATIC_READ : GL_STATIC_DRAW);
}

CallersPixelBuffer::~CallersPixelBuffer() {
    glBindBuffer(target, 0);
    glDeleteBuffers(1, &buffer);
}

bool CallersPixelBuffer::StillBound() const {
    GLint bound = 0;
    glGetIntegerv(
        target == GL_PIXEL_PACK_BUFFER ? GL_PIXEL_PACK_BUFFER_BINDING : GL_PIXEL_UNPACK_BUFFER_BINDING,
        &bound);
    return GLuint(bound) == buffer;
}

}  // namespace abinitio::test
