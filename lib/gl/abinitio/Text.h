// Text.h: FreeType text (ch. 17). A Font rasterises printable ASCII and Latin-1 (32-126, 160-255)
// into ONE atlas texture and draws a whole string with ONE draw call: at a pixel position, at a
// projected 3-D point, or under any mat4 (and, per vertex, any warp: text on a curve, sec. 17.3).
// The book-style free functions keep a current font per GL context, with an atlas per pixel size so
// small text stays crisp. The default font (Open Sans, from assets/fonts) needs no configuration;
// a missing or bad font file is reported by name and the default is used instead.
// Strings are UTF-8 where they form valid sequences of code points up to 255, otherwise Latin-1 bytes;
// anything outside the character set shows as '?', and '\n' starts a new line.
// A string at whole pixels (its texels on pixels, as screen text at a whole-pixel position has them;
// no warp) is drawn from its own coverage texture, composed from the atlas on the CPU when first seen
// and kept: one quad instead of two triangles per glyph, which is what costs on a software rasteriser
// (llvmpipe sets up each triangle; 7,200 of them for 3,600 glyphs), and the glyphs' own pixels.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "abinitio/GLObjects.h"
#include "abinitio/VecMat.h"

namespace abinitio {

// Maps a point of text space (pixels at the drawn size, x along the baseline) to the space that the
// Draw transform takes to clip space; applied to every glyph corner, so it may bend the text.
using TextWarp = std::function<vec3(vec2 textPoint)>;

// One font file at one pixel size (pixels per em), its glyphs in one GL_R8 atlas. Move-only; it owns
// GL objects of the context current when it was loaded.
class Font {
public:
    // Loads fontFile ("" = the default font) at pixelHeight. A missing or bad file gives false, with
    // *error (or stderr when error is null) naming it, and the default font is loaded in its place.
    bool Load(const std::string &fontFile, int pixelHeight, std::string *error = nullptr);
    // True if some font (perhaps the default after a failure) is loaded and can draw.
    bool Loaded() const { return bool(atlas); }
    // The font file actually loaded, and the pixel size its atlas was rasterised at.
    const std::string &File() const { return file; }
    int PixelHeight() const { return pixelHeight; }
    // Width in pixels of text at size (pixels per em): advances summed, the widest line if several.
    float TextWidth(std::string_view text, float size) const;
    // Font metrics at size, in pixels: above the baseline, below it (negative), baseline to baseline.
    float Ascender(float size) const { return ascender * size / pixelHeight; }
    float Descender(float size) const { return descender * size / pixelHeight; }
    float LineHeight(float size) const { return lineHeight * size / pixelHeight; }
    // Draws text with the left end of its baseline at pixel (x, y) (origin lower left) of a width x
    // height viewport, over everything (no depth test). Returns where the next glyph would go.
    vec2 Draw(std::string_view text, float x, float y, int width, int height, vec3 color, float size);
    // Draws text from text space (pixels at size; baseline along +x from the origin, y up) through warp,
    // if given, then transform to clip space; depth testing is left as the caller set it.
    // Returns the text-space point where the next glyph would go.
    vec2 Draw(std::string_view text, const mat4 &transform, vec3 color, float size,
              const TextWarp &warp = nullptr);
    // The atlas texture and its size in texels.
    GLuint Atlas() const { return atlas; }
    int AtlasWidth() const { return atlasWidth; }
    int AtlasHeight() const { return atlasHeight; }

private:
    struct Glyph {
        bool present = false;
        int width = 0, height = 0, left = 0, top = 0;  // bitmap size and bearing, pixels at pixelHeight
        float advance = 0;                             // pen advance, pixels at pixelHeight
        float u0 = 0, v0 = 0, u1 = 0, v1 = 0;          // atlas rectangle, v0 at the glyph's top
        int ax = 0, ay = 0;                            // its top-left texel in the atlas
    };
    // A string's coverage, composed from the atlas at pixelHeight: texels [x0, x0 + width) x [y0, y0 +
    // height) of text space at scale 1 (the box around its ink), and the pen's end.
    struct CachedString {
        Texture texture;  // none if it has no ink (or is too big for GL)
        int x0 = 0, y0 = 0, width = 0, height = 0;
        float endX = 0, endY = 0;
    };
    // Hashes string keys without building a std::string for a look-up.
    struct KeyHash {
        using is_transparent = void;
        size_t operator()(std::string_view s) const { return std::hash<std::string_view>()(s); }
    };
    bool Build(const std::string &fontFile, int pixelHeight, std::string *error);
    const Glyph &GlyphFor(unsigned code) const;
    // The cached coverage of text, composed when first asked for.
    const CachedString *Cached(std::string_view text);
    // Composes the coverage texture of text into s.
    void Compose(std::string_view text, CachedString &s) const;
    Glyph glyphs[256];
    std::vector<uint8_t> atlasTexels;  // a CPU copy of the atlas, rows top-down, for Compose
    bool wholePixels = false;  // advances and line height whole pixels: a cached string matches exactly
    std::unordered_map<std::string, CachedString, KeyHash, std::equal_to<>> strings;
    size_t cachedTexels = 0;  // in strings' textures
    std::string file;
    int pixelHeight = 0, atlasWidth = 0, atlasHeight = 0;
    float ascender = 0, descender = 0, lineHeight = 0;
    Texture atlas;
    VertexArray vao;
    Buffer vbo;
    size_t capacity = 0;  // bytes in vbo
};

// Counts for tests and benchmarks: atlases rasterised and draw calls made since the program began.
struct TextStats {
    int atlasesBuilt = 0;
    int drawCalls = 0;
    int stringsComposed = 0;  // strings given their own coverage texture (drawn at whole pixels)
};
const TextStats &GetTextStats();

// The default font (Open Sans) and the monospace one (Hack) found as assets; "" if not found.
std::string DefaultFontFile();
std::string MonospaceFontFile();

// Makes fontFile ("" = default) the current font of this GL context and rasterises it at pixelHeight.
// False with *error (or stderr) naming the file if it is missing or bad; the default font is then current.
bool SetCharacterSet(const std::string &fontFile = "", int pixelHeight = 32, std::string *error = nullptr);
// The current font of this GL context at a size: its atlas is made once per (rounded) size and kept.
Font &GetFont(float size);

// printf-style text with the left end of its baseline at pixel (x, y) of the current viewport (origin
// lower left), size in pixels per em, over everything. Returns where the next glyph would go.
vec2 RenderText(float x, float y, vec3 color, float size, const char *format, ...)
    __attribute__((format(printf, 5, 6)));
// As above, anchored at the projection of 3-D point p under fullview (nothing if p is behind the eye).
vec2 RenderText(vec3 p, const mat4 &fullview, vec3 color, float size, const char *format, ...)
    __attribute__((format(printf, 5, 6)));
// Arbitrary orientation: text space (pixels at size, baseline along +x from the origin) mapped by
// transform to clip space, e.g. fullview * a model matrix, or ScreenMode(w, h) * Translate * RotateZ.
vec2 RenderText(const mat4 &transform, vec3 color, float size, const char *format, ...)
    __attribute__((format(printf, 4, 5)));
// The book's argument order (sec. 17.4: `RenderText(buf, 0, 0, vec3(0,0,0), 10, camera.fullview*f)`):
// text (not a format) with the left end of its baseline at (x, y) of text space, where size is the em
// height, mapped by view to clip space. ScreenMode() as view gives pixels; fullview * frame lays the
// text in the frame's xy-plane at size units of that frame. Returns where the next glyph would go.
vec2 RenderText(const char *text, float x, float y, vec3 color, float size, const mat4 &view);
// Width in pixels of text in the current font at size.
float TextWidth(std::string_view text, float size);
// Labels 3-D point p with the number n (sec. 12.7), e.g. to number a mesh's vertices.
void Number(vec3 p, const mat4 &fullview, int n, vec3 color = vec3(0, 0, 0), float size = 12);
// Forgets this GL context's fonts (deleting their GL objects); call before destroying a context
// that drew text if the program goes on using others.
void ReleaseTextResources();

}  // namespace abinitio
