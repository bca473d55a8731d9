#include "abinitio/Text.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/ContextResources.h"
#include "abinitio/Texture.h"

namespace abinitio {

namespace {

TextStats stats;

// A new coverage texture (one byte a texel, GL_R8) of w x h texels, clamped to its edge and filtered
// as asked, made on unit 0; the caller's active unit and unit 0's binding are put back.
Texture CoverageTexture(int w, int h, const uint8_t *texels, GLint filter) {
    GLint activeUnit = 0, bound = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &activeUnit);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    Texture t;
    t.Create();
    glBindTexture(GL_TEXTURE_2D, t);
    UploadTexels(GL_R8, w, h, GL_RED, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, GLuint(bound));
    glActiveTexture(GLenum(activeUnit));
    return t;
}

const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    in vec2 uv;
    out vec2 vuv;
    uniform mat4 transform;
    void main() {
        vuv = uv;
        gl_Position = transform * vec4(point, 1);
    }
)";

// The atlas holds coverage; fully uncovered fragments are discarded so they write no depth.
const char *pixelShader = R"(
    #version 410 core
    in vec2 vuv;
    out vec4 pColor;
    uniform sampler2D glyphs;
    uniform vec3 color;
    void main() {
        float a = texture(glyphs, vuv).r;
        if (a < 1. / 255.) discard;
        pColor = vec4(color, a);
    }
)";

// The fonts and the shared text program of one GL context (GL objects are not shared between contexts).
struct ContextText {
    Program program;
    std::map<std::pair<std::string, int>, std::unique_ptr<Font>> fonts;  // by (file, pixel size)
    std::string currentFile;                                             // "" until first needed
};

// The text state of the current context, or nullptr if no context is current.
ContextText *CurrentText() { return ContextIsCurrent() ? &CurrentResources().Get<ContextText>() : nullptr; }

// The text program of the current context, compiled on first use (0 if it fails or there is no context).
GLuint TextProgram() {
    ContextText *text = CurrentText();
    if (!text) return 0;
    if (!text->program) text->program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
    return text->program;
}

// The one FreeType library of the process (the original initialised one per font), or nullptr.
FT_Library Library(std::string *error) {
    static FT_Library library = nullptr;
    static FT_Error status = FT_Init_FreeType(&library);
    if (status) {
        *error = "cannot initialise FreeType (error " + std::to_string(status) + ")";
        return nullptr;
    }
    return library;
}

// A FreeType error code as words where the library was built with its error strings.
std::string FreeTypeError(FT_Error e) {
    const char *s = FT_Error_String(e);
    return s ? std::string(s) : "FreeType error " + std::to_string(e);
}

// Calls f with each character code of text: UTF-8 sequences decode to their code point (above 255
// becomes '?'); a byte that starts no valid sequence is taken as Latin-1.
template <class F>
void ForEachCode(std::string_view text, F &&f) {
    for (size_t i = 0; i < text.size();) {
        unsigned char c = text[i];
        int n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 1;
        bool valid = n > 1 && i + n <= text.size();
        unsigned code = n == 2 ? c & 0x1F : n == 3 ? c & 0x0F : c & 0x07;
        for (int k = 1; valid && k < n; k++) {
            unsigned char next = text[i + k];
            valid = (next & 0xC0) == 0x80;
            code = (code << 6) | (next & 0x3F);
        }
        if (!valid) {
            f(unsigned(c));
            i++;
        } else {
            f(code <= 255 ? code : unsigned('?'));
            i += n;
        }
    }
}

// The pixel size of the atlas used for text of a size: exact up to 64 pixels (hinted, crisp), then a
// few steps so that zooming text does not rasterise a new atlas at every size.
int AtlasSize(float size) {
    int s = int(std::lround(size));
    if (s <= 64) return std::max(s, 6);
    for (int step : {96, 128, 192})
        if (s <= step) return step;
    return 256;
}

// Text of a printf format and its arguments (no length limit).
std::string Format(const char *format, va_list args) {
    if (!format) return "";
    va_list copy;
    va_copy(copy, args);
    int n = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    if (n <= 0) return "";
    std::vector<char> buffer(size_t(n) + 1);
    std::vsnprintf(buffer.data(), buffer.size(), format, args);
    return std::string(buffer.data(), size_t(n));
}

// The width and height of the current viewport.
int2 ViewportSize() {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, v);
    return int2(v[2], v[3]);
}

// A glyph's coverage bitmap, rows top-down, while the atlas is packed.
struct Bitmap {
    int width = 0, height = 0;
    std::vector<uint8_t> rows;
};

}  // namespace

const TextStats &GetTextStats() { return stats; }

// Open Sans from the assets, else the system's copy, else DejaVu Sans (installed with most Debian systems).
std::string DefaultFontFile() {
    std::string file = FindAsset("fonts/OpenSans-Regular.ttf");
    for (const char *system : {"/usr/share/fonts/truetype/open-sans/OpenSans-Regular.ttf",
                               "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"})
        if (file.empty() && access(system, R_OK) == 0) file = system;
    return file;
}

std::string MonospaceFontFile() {
    std::string file = FindAsset("fonts/Hack-Regular.ttf");
    const char *system = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
    return !file.empty() ? file : access(system, R_OK) == 0 ? system : "";
}

bool Font::Load(const std::string &fontFile, int height, std::string *error) {
    std::string message;
    std::string wanted = fontFile.empty() ? DefaultFontFile() : fontFile;
    bool ok = false;
    if (wanted.empty())
        message =
            "no default font: fonts/OpenSans-Regular.ttf is not in $ABINITIO_ASSET_DIR, beside the "
            "executable or in the source tree's assets";
    else
        ok = Build(wanted, height, &message);
    // Fall back to the default font, so text still shows.
    if (!ok && !fontFile.empty()) {
        std::string fallback = DefaultFontFile(), ignored;
        if (!fallback.empty() && fallback != wanted && Build(fallback, height, &ignored))
            message += "; using the default font " + fallback;
        else
            message += "; no default font could be loaded either";
    }
    if (error)
        *error = ok ? "" : message;
    else if (!ok)
        std::fprintf(stderr, "Font: %s\n", message.c_str());
    return ok;
}

bool Font::Build(const std::string &fontFile, int height, std::string *error) {
    height = std::clamp(height, 4, 512);
    FT_Library library = Library(error);
    if (!library) return false;
    if (!TextProgram()) {
        *error = "cannot draw text with " + fontFile + ": no GL context, or the text shader failed";
        return false;
    }
    if (access(fontFile.c_str(), R_OK) != 0) {
        *error = "cannot open font " + fontFile + ": no such readable file";
        return false;
    }
    FT_Face face = nullptr;
    if (FT_Error e = FT_New_Face(library, fontFile.c_str(), 0, &face)) {
        *error = "cannot load font " + fontFile + ": " + FreeTypeError(e);
        return false;
    }
    if (FT_Error e = FT_Set_Pixel_Sizes(face, 0, FT_UInt(height))) {
        *error =
            "cannot size font " + fontFile + " to " + std::to_string(height) + " pixels: " + FreeTypeError(e);
        FT_Done_Face(face);
        return false;
    }
    // Rasterise printable ASCII and Latin-1 (Unicode code points 160-255 are the Latin-1 characters).
    Glyph loaded[256];
    std::vector<Bitmap> bitmaps(256);
    int count = 0;
    for (unsigned code = 32; code < 256; code++) {
        if (code >= 127 && code < 160) continue;
        if (FT_Load_Char(face, code, FT_LOAD_RENDER)) continue;
        FT_GlyphSlot slot = face->glyph;
        const FT_Bitmap &b = slot->bitmap;
        if (b.width * b.rows > 0 && b.pixel_mode != FT_PIXEL_MODE_GRAY) continue;
        Glyph &g = loaded[code];
        g.present = true;
        g.width = int(b.width), g.height = int(b.rows), g.left = slot->bitmap_left, g.top = slot->bitmap_top;
        g.advance = slot->advance.x / 64.f;
        Bitmap &bitmap = bitmaps[code];
        bitmap.width = g.width, bitmap.height = g.height;
        bitmap.rows.resize(size_t(g.width) * g.height);
        // A negative pitch means the rows are stored bottom-up.
        int pitch = std::abs(b.pitch);
        for (int r = 0; r < g.height; r++) {
            const uint8_t *src = b.buffer + size_t(b.pitch >= 0 ? r : g.height - 1 - r) * pitch;
            std::copy(src, src + g.width, &bitmap.rows[size_t(r) * g.width]);
        }
        count++;
    }
    float asc = face->size->metrics.ascender / 64.f, desc = face->size->metrics.descender / 64.f;
    float line = face->size->metrics.height / 64.f;
    FT_Done_Face(face);
    if (count == 0 || !loaded[int('H')].present) {
        *error = "font " + fontFile + " has no glyphs for the ASCII letters";
        return false;
    }
    // Shelf-pack the glyphs into one atlas, a power of two wide, with empty texels between them so
    // bilinear filtering never picks up a neighbour.
    const int pad = 2;
    size_t area = 0;
    int widest = 0;
    for (const Bitmap &b : bitmaps)
        area += size_t(b.width + pad) * (b.height + pad), widest = std::max(widest, b.width);
    int w = 64;
    while (size_t(w) * w < area * 5 / 4 || w < widest + 2 * pad) w *= 2;
    int x = pad, y = pad, shelf = 0;
    std::vector<int2> where(256);
    for (unsigned code = 0; code < 256; code++) {
        const Bitmap &b = bitmaps[code];
        if (!loaded[code].present || b.width == 0) continue;
        if (x + b.width + pad > w) x = pad, y += shelf + pad, shelf = 0;
        where[code] = int2(x, y);
        x += b.width + pad;
        shelf = std::max(shelf, b.height);
    }
    int h = y + shelf + pad;
    std::vector<uint8_t> texels(size_t(w) * h, 0);
    for (unsigned code = 0; code < 256; code++) {
        const Bitmap &b = bitmaps[code];
        Glyph &g = loaded[code];
        if (!g.present || b.width == 0) continue;
        // Texel row y + r holds bitmap row r, so the glyph's top is at v0 and its bottom at v1.
        for (int r = 0; r < b.height; r++)
            std::copy(&b.rows[size_t(r) * b.width], &b.rows[size_t(r + 1) * b.width],
                      &texels[size_t(where[code].i2 + r) * w + where[code].i1]);
        g.ax = where[code].i1, g.ay = where[code].i2;
        g.u0 = float(where[code].i1) / w, g.u1 = float(where[code].i1 + b.width) / w;
        g.v0 = float(where[code].i2) / h, g.v1 = float(where[code].i2 + b.height) / h;
    }
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (w > maxSize || h > maxSize) {
        *error = "font " + fontFile + " at " + std::to_string(height) +
                 " pixels needs a larger atlas than GL allows";
        return false;
    }
    atlas = CoverageTexture(w, h, texels.data(), GL_LINEAR);
    std::copy(loaded, loaded + 256, glyphs);
    file = fontFile, pixelHeight = height, atlasWidth = w, atlasHeight = h;
    ascender = asc, descender = desc, lineHeight = line;
    atlasTexels = std::move(texels);
    strings.clear(), cachedTexels = 0;
    // Hinted fonts advance by whole pixels; only then does a composed string match the glyphs drawn one
    // by one (pixel for pixel where they do not overlap), so only then are strings cached.
    wholePixels = line == std::floor(line);
    for (const Glyph &g : glyphs) wholePixels &= g.advance == std::floor(g.advance);
    stats.atlasesBuilt++;
    return true;
}

const Font::Glyph &Font::GlyphFor(unsigned code) const {
    if (code < 256 && glyphs[code].present) return glyphs[code];
    return glyphs[int('?')];
}

float Font::TextWidth(std::string_view text, float size) const {
    if (!Loaded()) return 0;
    float scale = size / pixelHeight, x = 0, widest = 0;
    ForEachCode(text, [&](unsigned code) {
        if (code == '\n')
            x = 0;
        else
            widest = std::max(widest, x += GlyphFor(code).advance * scale);
    });
    return widest;
}

vec2 Font::Draw(std::string_view text, float x, float y, int width, int height, vec3 color, float size) {
    // An overlay: drawn over the scene whatever its depth.
    GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_TEST);
    vec2 end = Draw(text, ScreenMode(width, height) * Translate(x, y, 0), color, size);
    if (depth) glEnable(GL_DEPTH_TEST);
    return end + vec2(x, y);
}

const Font::CachedString *Font::Cached(std::string_view text) {
    // then the cache starts afresh (labels that keep changing): at most about 4 MB of textures
    constexpr size_t kMostStrings = 4096, kMostTexels = 4 << 20;
    auto it = strings.find(text);
    if (it != strings.end()) return &it->second;
    if (strings.size() >= kMostStrings || cachedTexels >= kMostTexels) strings.clear(), cachedTexels = 0;
    CachedString &s = strings.emplace(std::string(text), CachedString()).first->second;
    Compose(text, s);
    cachedTexels += size_t(s.width) * size_t(s.height);
    return &s;
}

void Font::Compose(std::string_view text, CachedString &s) const {
    // the glyphs' top-left corners in text space at scale 1 (y up), and the box around their ink
    struct Placed {
        const Glyph *g;
        int x, top;
    };
    std::vector<Placed> placed;
    int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
    float penX = 0, penY = 0;
    ForEachCode(text, [&](unsigned code) {
        if (code == '\n') {
            penX = 0, penY -= lineHeight;
            return;
        }
        const Glyph &g = GlyphFor(code);
        if (g.width > 0 && g.height > 0) {
            int x = int(penX) + g.left, top = int(penY) + g.top;
            placed.push_back({&g, x, top});
            x0 = std::min(x0, x), x1 = std::max(x1, x + g.width);
            y0 = std::min(y0, top - g.height), y1 = std::max(y1, top);
        }
        penX += g.advance;
    });
    s.endX = penX, s.endY = penY;
    if (placed.empty()) return;
    s.x0 = x0, s.y0 = y0, s.width = x1 - x0, s.height = y1 - y0;
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (s.width > maxSize || s.height > maxSize) return;  // drawn glyph by glyph instead
    // texel row j (bottom-up, as GL stores it) covers text-space y in [y0 + j, y0 + j + 1]; where two
    // glyphs' ink overlaps it combines as blending one after the other would, a + b - ab (to within a
    // level of rounding: such a string is always drawn from its texture, so its frames never differ)
    std::vector<uint8_t> texels(size_t(s.width) * size_t(s.height), 0);
    for (const Placed &p : placed)
        for (int r = 0; r < p.g->height; r++) {
            const uint8_t *src = &atlasTexels[size_t(p.g->ay + r) * size_t(atlasWidth) + size_t(p.g->ax)];
            uint8_t *dst = &texels[size_t(p.top - r - 1 - y0) * size_t(s.width) + size_t(p.x - x0)];
            for (int c = 0; c < p.g->width; c++)
                dst[c] = uint8_t(dst[c] + src[c] - (dst[c] * src[c] + 127) / 255);
        }
    s.texture = CoverageTexture(s.width, s.height, texels.data(), GL_NEAREST);
    stats.stringsComposed++;
}

namespace {

// True if transform, with a texel `scale` units of text space, puts one texel on one pixel of the
// current viewport, unrotated, and text-space point (x, y) on a pixel corner: then filtering only
// reproduces the texels, and a cached string sampled nearest gives the glyphs' picture exactly.
bool TexelsOnPixels(const mat4 &transform, float scale, float x, float y) {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, v);
    auto pixel = [&](float px, float py, vec2 &out) {
        vec4 c = transform * vec4(px, py, 0, 1);
        if (std::fabs(c.w - 1) > 1e-6f) return false;
        out = vec2(v[0] + (c.x + 1) * .5f * v[2], v[1] + (c.y + 1) * .5f * v[3]);
        return true;
    };
    vec2 p00, p10, p01;
    if (!pixel(x, y, p00) || !pixel(x + 64 * scale, y, p10) || !pixel(x, y + 64 * scale, p01)) return false;
    auto near = [](float a, float b) { return std::fabs(a - b) < 1e-3f; };
    return near(p10.x - p00.x, 64) && near(p10.y, p00.y) && near(p01.y - p00.y, 64) && near(p01.x, p00.x) &&
           near(p00.x, std::round(p00.x)) && near(p00.y, std::round(p00.y));
}

}  // namespace

vec2 Font::Draw(std::string_view text, const mat4 &transform, vec3 color, float size, const TextWarp &warp) {
    if (!Loaded()) return vec2(0, 0);
    // Two triangles per visible glyph, each vertex a text-space point and its atlas uv (or, for a
    // cached string, two triangles of its own texture).
    struct Vertex {
        vec3 point;
        vec2 uv;
    };
    std::vector<Vertex> vertices;
    float scale = size / pixelHeight;
    GLuint texture = atlas;
    vec2 pen(0, 0);
    // Only text whose texels land on pixels is cached: there the string's texture, sampled nearest,
    // gives the picture its glyphs give (filtering between pixels would not), to within a level of
    // rounding where two glyphs' ink overlaps.
    const CachedString *cached =
        !warp && wholePixels && TexelsOnPixels(transform, scale, 0, 0) ? Cached(text) : nullptr;
    if (cached && (cached->texture || cached->width == 0)) {
        pen = vec2(cached->endX, cached->endY) * scale;
        if (cached->width == 0) return pen;  // no ink
        float x0 = cached->x0 * scale, y0 = cached->y0 * scale;
        float x1 = x0 + cached->width * scale, y1 = y0 + cached->height * scale;
        float u0 = 0, u1 = 1, v0 = 0, v1 = 1;
        vec2 p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
        vec2 uv[4] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
        for (int i : {0, 1, 2, 0, 2, 3}) vertices.push_back({vec3(p[i].x, p[i].y, 0), uv[i]});
        texture = cached->texture;
    }
    if (vertices.empty()) vertices.reserve(text.size() * 6);
    ForEachCode(vertices.empty() ? text : std::string_view(), [&](unsigned code) {
        if (code == '\n') {
            pen = vec2(0, pen.y - lineHeight * scale);
            return;
        }
        const Glyph &g = GlyphFor(code);
        if (g.width > 0 && g.height > 0) {
            float x0 = pen.x + g.left * scale, x1 = x0 + g.width * scale;
            float y1 = pen.y + g.top * scale, y0 = y1 - g.height * scale;
            vec2 p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
            vec2 uv[4] = {{g.u0, g.v1}, {g.u1, g.v1}, {g.u1, g.v0}, {g.u0, g.v0}};
            for (int i : {0, 1, 2, 0, 2, 3})
                vertices.push_back({warp ? warp(p[i]) : vec3(p[i].x, p[i].y, 0), uv[i]});
        }
        pen.x += g.advance * scale;
    });
    GLuint program = TextProgram();
    if (vertices.empty() || !program) return pen;
    // Save the state this changes, so text can be drawn in the middle of any demo's Display.
    GLint oldProgram = 0, oldVao = 0, oldBuffer = 0, oldUnit = 0, oldTexture = 0;
    GLint blendSrc = 0, blendDst = 0, blendSrcAlpha = 0, blendDstAlpha = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &oldProgram);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &oldVao);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &oldBuffer);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &oldUnit);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrc);
    glGetIntegerv(GL_BLEND_DST_RGB, &blendDst);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha);
    GLboolean blend = glIsEnabled(GL_BLEND), cull = glIsEnabled(GL_CULL_FACE);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &oldTexture);

    if (!vao) {
        vao.Create();
        vbo.Create();
    }
    vao.Bind();
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    size_t bytes = vertices.size() * sizeof(Vertex);
    // Grow the buffer as needed; otherwise orphan it, so the driver need not wait for the last draw.
    if (bytes > capacity) capacity = std::max(bytes, 2 * capacity);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity), nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), vertices.data());
    glUseProgram(program);
    VertexAttribPointer(program, "point", 3, sizeof(Vertex), (void *)0);
    VertexAttribPointer(program, "uv", 2, sizeof(Vertex), (void *)offsetof(Vertex, uv));
    SetUniform(program, "transform", transform);
    SetUniform(program, "color", color);
    SetUniform(program, "glyphs", 0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);  // text seen from behind (under a 3-D transform) still shows
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
    stats.drawCalls++;

    glBindTexture(GL_TEXTURE_2D, GLuint(oldTexture));
    glActiveTexture(GLenum(oldUnit));
    glBlendFuncSeparate(GLenum(blendSrc), GLenum(blendDst), GLenum(blendSrcAlpha), GLenum(blendDstAlpha));
    if (!blend) glDisable(GL_BLEND);
    if (cull) glEnable(GL_CULL_FACE);
    // A program deleted while current lives on only until replaced, so it may be gone by now.
    glUseProgram(oldProgram && glIsProgram(GLuint(oldProgram)) ? GLuint(oldProgram) : 0);
    glBindVertexArray(GLuint(oldVao));
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(oldBuffer));
    return pen;
}

bool SetCharacterSet(const std::string &fontFile, int pixelHeight, std::string *error) {
    ContextText *text = CurrentText();
    std::string wanted = fontFile.empty() ? DefaultFontFile() : fontFile;
    if (!text) {
        std::string message = "cannot set font " + wanted + ": no current GL context";
        if (error)
            *error = message;
        else
            std::fprintf(stderr, "SetCharacterSet: %s\n", message.c_str());
        return false;
    }
    std::unique_ptr<Font> &font = text->fonts[{wanted, pixelHeight}];
    bool ok = true;
    if (!font) {
        font = std::make_unique<Font>();
        ok = font->Load(wanted, pixelHeight, error);
    } else if (font->File() != wanted) {
        std::string message = "cannot load font " + wanted +
                              " (reported when first tried); using the default font " + font->File();
        if (error)
            *error = message;
        else
            std::fprintf(stderr, "SetCharacterSet: %s\n", message.c_str());
        ok = false;
    } else if (error) {
        error->clear();
    }
    // After a failure the fallback (if any) becomes current, so later sizes do not retry the bad file.
    text->currentFile = font->Loaded() ? font->File() : wanted;
    return ok && font->File() == wanted;
}

Font &GetFont(float size) {
    static Font none;  // drawn with when there is no context: it draws nothing
    ContextText *text = CurrentText();
    if (!text) return none;
    if (text->currentFile.empty()) text->currentFile = DefaultFontFile();
    std::unique_ptr<Font> &font = text->fonts[{text->currentFile, AtlasSize(size)}];
    if (!font) {
        font = std::make_unique<Font>();
        font->Load(text->currentFile, AtlasSize(size));  // errors go to stderr, once per size
    }
    return *font;
}

vec2 RenderText(float x, float y, vec3 color, float size, const char *format, ...) {
    va_list args;
    va_start(args, format);
    std::string text = Format(format, args);
    va_end(args);
    int2 viewport = ViewportSize();
    return GetFont(size).Draw(text, x, y, viewport.i1, viewport.i2, color, size);
}

vec2 RenderText(vec3 p, const mat4 &fullview, vec3 color, float size, const char *format, ...) {
    va_list args;
    va_start(args, format);
    std::string text = Format(format, args);
    va_end(args);
    int2 viewport = ViewportSize();
    vec2 s = ScreenPoint(p, fullview, viewport.i1, viewport.i2);
    // Behind the eye the projection flips through infinity: show nothing rather than a mirrored label.
    if ((fullview * vec4(p, 1)).w <= 0) return s;
    return GetFont(size).Draw(text, s.x, s.y, viewport.i1, viewport.i2, color, size);
}

vec2 RenderText(const mat4 &transform, vec3 color, float size, const char *format, ...) {
    va_list args;
    va_start(args, format);
    std::string text = Format(format, args);
    va_end(args);
    return GetFont(size).Draw(text, transform, color, size);
}

// The text starts at (x, y) of text space, which view maps to clip space.
vec2 RenderText(const char *text, float x, float y, vec3 color, float size, const mat4 &view) {
    if (!text) return vec2(x, y);
    return vec2(x, y) + GetFont(size).Draw(text, view * Translate(x, y, 0), color, size);
}

float TextWidth(std::string_view text, float size) { return GetFont(size).TextWidth(text, size); }

void Number(vec3 p, const mat4 &fullview, int n, vec3 color, float size) {
    RenderText(p, fullview, color, size, "%d", n);
}

void ReleaseTextResources() {
    if (ContextText *text = CurrentText()) *text = ContextText();
}

}  // namespace abinitio
