// bench_text.cpp: a frame of 3,600 glyphs (40 lines of 90 characters, 14 pixels per em, on an 800x800
// target) drawn by the library's Text (one atlas, one draw call per string) and by the book's way,
// written here (sec. 17.2: a texture per glyph, and per glyph a glBindTexture, a glBufferSubData of
// its quad and a glDrawArrays), frame for frame in turn on the same headless context, so both see the
// same machine load; each frame ends with glFinish. Counters: both medians of wall-clock time and of
// process CPU time (llvmpipe's rasterizer threads included), ours_x and ours_cpu_x (how many times
// faster ours is: the median of the pairs' ratios), the goal (at least 10), the draw calls a frame of
// each (ours_draws, book_draws), and floor_ms: the same lines' boxes (each line's advance, ascender to
// descender) merely blended with a constant colour and opacity, no texture, one draw a line, timed after
// each pair; floor_x: the book's time over it, what text drawn as a quad per string would gain if its
// pixels cost no more than a blended flat colour.
// The first argument is the number of strings per frame: 40 (a RenderText per line) or 1 (one string
// with '\n' between the lines, so one draw call for the frame). The second is 1 when the text changes
// every frame (a frame number starts each line), so that every string ours draws is new: each frame
// composes 40 new string textures, ours at its slowest.
// Run: build/bench/bench_gl --benchmark_filter=Text
#include <benchmark/benchmark.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "abinitio/Draw.h"
#include "abinitio/GLXtras.h"
#include "abinitio/Headless.h"
#include "abinitio/RenderTarget.h"
#include "abinitio/Text.h"

using namespace abinitio;

namespace {

constexpr int kLines = 40, kColumns = 90, kSize = 14, kTarget = 800;

// Keeps freed memory in the process (for both sides and llvmpipe's threads alike), so that no time
// depends on when glibc gives memory back: the book's way has llvmpipe flush a scene for every glyph
// (each glBufferSubData of a buffer a queued draw reads), and with glibc's default thresholds that cost
// 1.3 M page faults a run and moved its frame from 12 to 48 ms between runs. Set before main, so before
// the context; it made the book's way faster and steadier and the ratio smaller.
const bool steadyMalloc = [] {
    bool ok = mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1 &&
              mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;  // glibc's largest
    if (!ok) std::fprintf(stderr, "bench_text: mallopt refused; times may move with glibc's trimming\n");
    return ok;
}();

// The book's text shaders (sec. 17.2): a quad's point and uv per vertex, the glyph's texture as opacity.
const char *bookVertex = R"(
    #version 410 core
    in vec4 pointUv;
    out vec2 uv;
    uniform mat4 view;
    void main() {
        gl_Position = view * vec4(pointUv.xy, 0, 1);
        uv = pointUv.zw;
    }
)";
const char *bookPixel = R"(
    #version 410 core
    in vec2 uv;
    out vec4 pColor;
    uniform sampler2D glyphImage;
    uniform vec3 color;
    void main() {
        pColor = vec4(color, texture(glyphImage, uv).r);
    }
)";

// The floor: each line's box (its width, ascender to descender) blended with one colour.
const char *floorVertex = R"(
    #version 410 core
    in vec2 point;
    uniform mat4 view;
    void main() { gl_Position = view * vec4(point, 0, 1); }
)";
const char *floorPixel = R"(
    #version 410 core
    out vec4 pColor;
    void main() { pColor = vec4(0, 0, 0, .5); }
)";

// The book's character set: one texture and the metrics of each printable ASCII character.
struct BookText {
    struct Character {
        GLuint texture = 0;
        int width = 0, height = 0, left = 0, top = 0;
        float advance = 0;
    } characters[128];
    GLuint program = 0, vao = 0, vbo = 0;

    // SetCharacterSet: FT_Load_Char and glTexImage2D per character; false if the font will not load.
    bool Init(const std::string &fontFile) {
        FT_Library ft = nullptr;
        FT_Face face = nullptr;
        if (FT_Init_FreeType(&ft) || FT_New_Face(ft, fontFile.c_str(), 0, &face)) return false;
        FT_Set_Pixel_Sizes(face, 0, kSize);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (int c = 32; c < 127; c++) {
            if (FT_Load_Char(face, FT_ULong(c), FT_LOAD_RENDER)) continue;
            FT_GlyphSlot g = face->glyph;
            Character &ch = characters[c];
            ch.width = int(g->bitmap.width), ch.height = int(g->bitmap.rows);
            ch.left = g->bitmap_left, ch.top = g->bitmap_top, ch.advance = g->advance.x / 64.f;
            glGenTextures(1, &ch.texture);
            glBindTexture(GL_TEXTURE_2D, ch.texture);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, ch.width, ch.height, 0, GL_RED, GL_UNSIGNED_BYTE,
                         g->bitmap.buffer);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        FT_Done_Face(face);
        FT_Done_FreeType(ft);
        program = LinkProgramViaCode(&bookVertex, &bookPixel);
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(1, &vbo);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, 16 * sizeof(float), nullptr, GL_STREAM_DRAW);
        glBindVertexArray(0);
        return program != 0;
    }
    // RenderText: the book's loop, a texture bind, a quad upload and a draw call per glyph.
    void Render(const std::string &text, float xp, float yp, vec3 color) {
        glUseProgram(program);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        GLint pointUv = glGetAttribLocation(program, "pointUv");
        glEnableVertexAttribArray(GLuint(pointUv));
        glVertexAttribPointer(GLuint(pointUv), 4, GL_FLOAT, GL_FALSE, 0, nullptr);
        SetUniform(program, "view", ScreenMode(kTarget, kTarget));
        SetUniform(program, "color", color);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glActiveTexture(GL_TEXTURE0);
        for (char c : text) {
            const Character &ch = characters[int(c) & 127];
            float x = xp + ch.left, y = yp - (ch.height - ch.top), w = float(ch.width), h = float(ch.height);
            glBindTexture(GL_TEXTURE_2D, ch.texture);
            float quad[][4] = {{x, y + h, 0, 0}, {x + w, y + h, 1, 0}, {x + w, y, 1, 1}, {x, y, 0, 1}};
            glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(quad), quad);
            glDrawArrays(GL_TRIANGLE_FAN, 0, 4);  // GL_QUADS in the book; core profile has none
            xp += ch.advance;
        }
        glDisable(GL_BLEND);
        glBindVertexArray(0);
    }
    void Release() {
        for (Character &ch : characters)
            if (ch.texture) glDeleteTextures(1, &ch.texture);
        glDeleteProgram(program);
        glDeleteBuffers(1, &vbo);
        glDeleteVertexArrays(1, &vao);
    }
};

// The lines of the frame: printable ASCII in turn, no spaces (every character is a glyph to draw).
std::vector<std::string> Lines() {
    std::vector<std::string> lines;
    for (int l = 0; l < kLines; l++) {
        std::string line;
        for (int c = 0; c < kColumns; c++) line += char(33 + (l * kColumns + c) % 94);
        lines.push_back(line);
    }
    return lines;
}

// The baseline height of line l, from the top of the target.
float Baseline(int l) { return kTarget - 18.f * (l + 1); }

// The wall-clock and the process CPU seconds (llvmpipe's rasterizer threads included) of a frame.
struct Times {
    double wall = 0, cpu = 0;
};

// The process's CPU time so far, in seconds, all threads together.
double ProcessSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The times of the text drawn by draw(), up to glFinish, on a frame cleared beforehand (the clear is not
// timed: it costs both sides the same and is not text).
template <typename F>
Times TimeFrame(F draw) {
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    double cpu = ProcessSeconds();
    auto start = std::chrono::steady_clock::now();
    draw();
    glFinish();
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            ProcessSeconds() - cpu};
}

double Median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// Alternates a frame of the book's way and a frame of ours, each frame kLines x kColumns glyphs.
void TextFrame(benchmark::State &state) {
    int strings = int(state.range(0));
    bool changing = state.range(1) != 0;
    std::string error;
    RenderTarget target;
    BookText book;
    if (!MakeHeadlessContextCurrent(Profile::Core, &error) || !target.Create(kTarget, kTarget, 0, &error) ||
        !book.Init(DefaultFontFile())) {
        state.SkipWithError(error.empty() ? "cannot load the default font" : error.c_str());
        return;
    }
    target.Bind();
    std::vector<std::string> lines = Lines();
    std::string page;
    for (const std::string &line : lines) page += line + "\n";
    vec3 black(0, 0, 0);
    auto bookFrame = [&] {
        for (int l = 0; l < kLines; l++) book.Render(lines[size_t(l)], 10, Baseline(l), black);
    };
    // the floor's boxes, two triangles a line, in one buffer
    std::vector<vec2> boxes;
    Font &font = GetFont(kSize);
    for (int l = 0; l < kLines; l++) {
        float x0 = 10, x1 = 10 + font.TextWidth(lines[size_t(l)], kSize);
        float y0 = Baseline(l) + font.Descender(kSize), y1 = Baseline(l) + font.Ascender(kSize);
        for (vec2 p : {vec2(x0, y0), vec2(x1, y0), vec2(x1, y1), vec2(x0, y0), vec2(x1, y1), vec2(x0, y1)})
            boxes.push_back(p);
    }
    GLuint floorProgram = LinkProgramViaCode(&floorVertex, &floorPixel), floorVao = 0, floorVbo = 0;
    glGenVertexArrays(1, &floorVao);
    glBindVertexArray(floorVao);
    glGenBuffers(1, &floorVbo);
    glBindBuffer(GL_ARRAY_BUFFER, floorVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(boxes.size() * sizeof(vec2)), boxes.data(), GL_STATIC_DRAW);
    VertexAttribPointer(floorProgram, "point", 2, 0, (void *)0);
    glBindVertexArray(0);
    auto floorFrame = [&] {
        glUseProgram(floorProgram);
        SetUniform(floorProgram, "view", ScreenMode(kTarget, kTarget));
        glBindVertexArray(floorVao);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        for (int l = 0; l < kLines; l++) glDrawArrays(GL_TRIANGLES, 6 * l, 6);
        glDisable(GL_BLEND);
        glBindVertexArray(0);
    };
    int frame = 0;
    auto ourFrame = [&] {
        if (changing) {  // a new frame number at the start of every line (the glyph count stays)
            frame++;
            page.clear();
            for (std::string &line : lines) {
                std::string number = std::to_string(1000000 + frame);
                line.replace(0, 6, number.substr(1));
                page += line + "\n";
            }
        }
        if (strings == 1)
            GetFont(kSize).Draw(page, 10, Baseline(0), kTarget, kTarget, black, kSize);
        else
            for (int l = 0; l < kLines; l++)
                RenderText(10, Baseline(l), black, kSize, "%s", lines[size_t(l)].c_str());
    };
    for (int warmUp = 0; warmUp < 3; warmUp++)
        TimeFrame(bookFrame), TimeFrame(ourFrame), TimeFrame(floorFrame);
    std::vector<double> bookWall, ourWall, wallRatios, bookCpu, ourCpu, cpuRatios, floorWall, floorRatios;
    bool bookFirst = true;  // the order alternates, so neither side always follows the other
    int drawsBefore = GetTextStats().drawCalls, frames = 0;
    for (auto _ : state) {
        Times b, o;
        if (bookFirst)
            b = TimeFrame(bookFrame), o = TimeFrame(ourFrame);
        else
            o = TimeFrame(ourFrame), b = TimeFrame(bookFrame);
        bookFirst = !bookFirst;
        double least = TimeFrame(floorFrame).wall;
        floorWall.push_back(least), floorRatios.push_back(b.wall / least);
        bookWall.push_back(b.wall), ourWall.push_back(o.wall), wallRatios.push_back(b.wall / o.wall);
        bookCpu.push_back(b.cpu), ourCpu.push_back(o.cpu), cpuRatios.push_back(b.cpu / o.cpu);
        state.SetIterationTime(o.wall);
        frames++;
    }
    // the goal's condition: one draw call a string (or a frame), which the book's way has per glyph
    state.counters["ours_draws"] = double(GetTextStats().drawCalls - drawsBefore) / std::max(frames, 1);
    state.counters["book_draws"] = kLines * kColumns;
    book.Release();
    glDeleteProgram(floorProgram);
    glDeleteBuffers(1, &floorVbo);
    glDeleteVertexArrays(1, &floorVao);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    state.counters["book_ms"] = 1e3 * Median(bookWall);
    state.counters["ours_ms"] = 1e3 * Median(ourWall);
    state.counters["ours_x"] = Median(wallRatios);
    state.counters["book_cpu_ms"] = 1e3 * Median(bookCpu);
    state.counters["ours_cpu_ms"] = 1e3 * Median(ourCpu);
    state.counters["ours_cpu_x"] = Median(cpuRatios);
    state.counters["goal_x"] = 10;
    state.counters["floor_ms"] = 1e3 * Median(floorWall);
    state.counters["floor_x"] = Median(floorRatios);
}

}  // namespace

BENCHMARK(TextFrame)
    ->ArgNames({"strings", "changing"})
    ->Args({40, 0})
    ->Args({1, 0})
    ->Args({40, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2);
