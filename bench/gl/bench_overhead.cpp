// bench_overhead.cpp: what the framework costs per frame. The same scene is drawn by a bare EGL + GL
// loop written here (its own context and framebuffer, uniform locations looked up once) and by the
// demo through DemoRunner on the library's headless context, frame for frame in turn, so that both
// see the same machine load; each frame ends with glFinish and is timed on a steady clock. The
// counters give both medians and the framework's overhead in percent (the goal: at most 5).
// Scenes: the chessboard (sec. 2.4: one quad, a pixel shader) and the cube in perspective (sec. 7.6:
// indexed triangles and line loops, a matrix a frame), at 512x512 and at 64x64, where the pixels
// cost little and a fixed cost per frame would show. No multisampling on either side.
// Run: build/bench/bench_gl --benchmark_filter=Overhead
#include <benchmark/benchmark.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "abinitio/DemoRunner.h"
#include "abinitio/Headless.h"
#include "abinitio/RenderTarget.h"
#include "abinitio/VecMat.h"
#include "kit/Cube.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// The chessboard demo's shaders, as the book writes them (ch02_chessboard.cpp).
const char *chessVertex = R"(
    #version 410 core
    const vec2 pts[4] = vec2[4](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(1, -1));
    void main() {
        gl_Position = vec4(pts[gl_VertexID], 0, 1);
    }
)";
const char *chessPixel = R"(
    #version 410 core
    uniform float windowWidth, windowHeight;
    uniform int mode = 0;
    out vec4 pColor;
    bool Odd(int i) { return i % 2 == 1; }
    void main() {
        vec2 squareSize = vec2(windowWidth, windowHeight) / 8;
        int col = int(gl_FragCoord.x / squareSize.x), row = int(gl_FragCoord.y / squareSize.y);
        bool black = Odd(row) == Odd(col);
        vec3 white = mode == 1 && row >= 4 ? vec3(1, 0, 0) : vec3(1);
        if (mode == 2) {
            vec2 d = (gl_FragCoord.xy - vec2(windowWidth, windowHeight) / 2) / squareSize;
            black = Odd(int(length(d)));
        }
        pColor = vec4(black ? vec3(0) : white, 1);
        if (mode == 3) {
            float t = (gl_FragCoord.x + gl_FragCoord.y) / (windowWidth + windowHeight);
            pColor = vec4(t, 0.25, 1 - t, 1);
        }
    }
)";

// The cube-persp demo's shaders (ch07_cube_persp.cpp).
const char *cubeVertex = R"(
    #version 410 core
    in vec3 point;
    in vec3 color;
    out vec3 vColor;
    uniform mat4 view;
    void main() {
        gl_Position = view*vec4(point, 1);
        vColor = color;
    }
)";
const char *cubePixel = R"(
    #version 410 core
    in vec3 vColor;
    out vec4 pColor;
    void main() {
        pColor = vec4(vColor, 1);
    }
)";

// A context of its own on the EGL display, current while the bare loop draws.
struct BareContext {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    // Creates a 4.5 (or 4.1) core context without any of the library's code; false if none.
    bool Create() {
        display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr) ||
            !eglBindAPI(EGL_OPENGL_API))
            return false;
        for (EGLint minor : {5, 1}) {
            EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   4,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   minor,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_NONE};
            context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
            if (context != EGL_NO_CONTEXT) return true;
        }
        return false;
    }
    bool MakeCurrent() const { return eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context); }
    // The display stays initialised: the library's own contexts share it.
    ~BareContext() {
        if (context == EGL_NO_CONTEXT) return;
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
    }
};

// Compiles and links a vertex and a pixel shader with plain GL calls; 0 on failure.
GLuint BareProgram(const char *vertex, const char *pixel) {
    GLuint program = glCreateProgram();
    for (auto [type, code] : {std::pair{GL_VERTEX_SHADER, vertex}, std::pair{GL_FRAGMENT_SHADER, pixel}}) {
        GLuint shader = glCreateShader(type);
        glShaderSource(shader, 1, &code, nullptr);
        glCompileShader(shader);
        glAttachShader(program, shader);
        glDeleteShader(shader);
    }
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    return linked ? program : 0;
}

// One scene drawn by bare GL calls into its own framebuffer (no multisampling).
class BareScene {
public:
    virtual ~BareScene() = default;
    virtual bool Init(int w, int h) {
        width = w, height = h;
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glGenRenderbuffers(2, renderbuffers);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers[0]);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  renderbuffers[1]);
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    virtual void Frame() = 0;
    void Release() {
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(2, renderbuffers);
        glDeleteVertexArrays(1, &vao);
        glDeleteBuffers(2, buffers);
        glDeleteProgram(program);
    }

protected:
    int width = 0, height = 0;
    GLuint fbo = 0, renderbuffers[2] = {}, vao = 0, buffers[2] = {}, program = 0;
};

class BareChessboard : public BareScene {
public:
    bool Init(int w, int h) override {
        if (!BareScene::Init(w, h) || !(program = BareProgram(chessVertex, chessPixel))) return false;
        widthLocation = glGetUniformLocation(program, "windowWidth");
        heightLocation = glGetUniformLocation(program, "windowHeight");
        modeLocation = glGetUniformLocation(program, "mode");
        return true;
    }
    void Frame() override {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glViewport(0, 0, width, height);
        glUseProgram(program);
        glUniform1f(widthLocation, float(width));
        glUniform1f(heightLocation, float(height));
        glUniform1i(modeLocation, 0);
        glBindVertexArray(vao);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    }

private:
    GLint widthLocation = -1, heightLocation = -1, modeLocation = -1;
};

class BareCube : public BareScene {
public:
    bool Init(int w, int h) override {
        if (!BareScene::Init(w, h) || !(program = BareProgram(cubeVertex, cubePixel))) return false;
        glGenBuffers(2, buffers);
        glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
        glBufferData(GL_ARRAY_BUFFER, sizeof(cube::points) + sizeof(cube::colors), nullptr, GL_STATIC_DRAW);
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(cube::points), cube::points);
        glBufferSubData(GL_ARRAY_BUFFER, sizeof(cube::points), sizeof(cube::colors), cube::colors);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(cube::triangles) + sizeof(cube::faces), nullptr,
                     GL_STATIC_DRAW);
        glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, sizeof(cube::triangles), cube::triangles);
        glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, sizeof(cube::triangles), sizeof(cube::faces), cube::faces);
        GLint point = glGetAttribLocation(program, "point"), color = glGetAttribLocation(program, "color");
        glEnableVertexAttribArray(GLuint(point));
        glVertexAttribPointer(GLuint(point), 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        glEnableVertexAttribArray(GLuint(color));
        glVertexAttribPointer(GLuint(color), 3, GL_FLOAT, GL_FALSE, 0,
                              reinterpret_cast<void *>(sizeof(cube::points)));
        viewLocation = glGetUniformLocation(program, "view");
        return true;
    }
    // The demo's first frame: solid on the left half, outlined on the right.
    void Frame() override {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glViewport(0, 0, width, height);
        glClearColor(.45f, .5f, .55f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        int half = std::max(1, width / 2);
        mat4 view = Perspective(30, float(half) / float(height), .001f, 500) * Translate(0, 0, -1) *
                    RotateY(-30) * RotateX(15) * Scale(.05f, .05f, .05f);
        glUseProgram(program);
        glUniformMatrix4fv(viewLocation, 1, GL_TRUE, &view[0][0]);
        glBindVertexArray(vao);
        glViewport(0, 0, half, height);
        glDrawElements(GL_TRIANGLES, 3 * cube::nTriangles, GL_UNSIGNED_INT, nullptr);
        glViewport(half, 0, half, height);
        for (int i = 0; i < cube::nFaces; i++)
            glDrawElements(GL_LINE_LOOP, 4, GL_UNSIGNED_INT,
                           reinterpret_cast<void *>(sizeof(cube::triangles) + i * sizeof(int4)));
    }

private:
    GLint viewLocation = -1;
};

double Median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

// Seconds that draw() and a glFinish take.
template <typename F>
double TimeFrame(F draw) {
    auto start = std::chrono::steady_clock::now();
    draw();
    glFinish();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Alternates a bare frame and a framework frame of the same scene at size x size.
void Overhead(benchmark::State &state, const char *id, BareScene &&bare) {
    int size = int(state.range(0));
    std::string error;
    const DemoInfo *info = FindDemo(id);
    BareContext context;
    if (!info || !context.Create() || !context.MakeCurrent() || !bare.Init(size, size)) {
        state.SkipWithError("cannot set up the bare EGL context and scene");
        return;
    }
    if (!MakeHeadlessContextCurrent(info->profile, &error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    std::vector<double> bareTimes, frameworkTimes;
    {
        RenderTarget target;
        DemoRunner runner;
        if (!target.Create(size, size, 0, &error)) {
            state.SkipWithError(error.c_str());
            return;
        }
        SetDefaultFramebuffer(target.DrawFramebuffer());
        if (!runner.Start(*info, "", size, size, &error)) {
            state.SkipWithError(error.c_str());
            return;
        }
        for (int warmUp = 0; warmUp < 3; warmUp++) {  // shaders finish compiling on first use
            context.MakeCurrent();
            TimeFrame([&] { bare.Frame(); });
            MakeHeadlessContextCurrent(info->profile, &error);
            TimeFrame([&] { runner.Display(0); });
        }
        auto timeBare = [&] {
            context.MakeCurrent();
            return TimeFrame([&] { bare.Frame(); });
        };
        auto timeFramework = [&] {
            MakeHeadlessContextCurrent(info->profile, &error);
            return TimeFrame([&] { runner.Display(0); });
        };
        bool bareFirst = true;  // the order alternates, so neither side always follows the other
        for (auto _ : state) {
            double b = 0, f = 0;
            if (bareFirst)
                b = timeBare(), f = timeFramework();
            else
                f = timeFramework(), b = timeBare();
            bareFirst = !bareFirst;
            bareTimes.push_back(b), frameworkTimes.push_back(f);
            state.SetIterationTime(b + f);
        }
        MakeHeadlessContextCurrent(info->profile, &error);
        SetDefaultFramebuffer(0);
    }
    context.MakeCurrent();
    bare.Release();
    MakeHeadlessContextCurrent(info->profile, &error);
    // The overhead from the pairs' differences: frames drawn moments apart share the machine's load,
    // which on a shared machine moves either side's own times far more than 5%.
    std::vector<double> differences(bareTimes.size());
    for (size_t i = 0; i < bareTimes.size(); i++) differences[i] = frameworkTimes[i] - bareTimes[i];
    double b = Median(bareTimes), f = Median(frameworkTimes);
    state.counters["bare_ms"] = 1e3 * b;
    state.counters["framework_ms"] = 1e3 * f;
    state.counters["overhead_%"] = b > 0 ? 100 * Median(differences) / b : 0;
}

void OverheadChessboard(benchmark::State &state) { Overhead(state, "chessboard", BareChessboard()); }
void OverheadCube(benchmark::State &state) { Overhead(state, "cube-persp", BareCube()); }

}  // namespace

BENCHMARK(OverheadChessboard)->Arg(512)->Arg(64)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK(OverheadCube)->Arg(512)->Arg(64)->Unit(benchmark::kMillisecond)->UseManualTime();
