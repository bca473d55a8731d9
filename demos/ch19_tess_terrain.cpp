// ch19_tess_terrain.cpp — Tessellation of a Height Field (book section 19.1, and its exercise)
// One quad patch, tessellated by the GPU (layout quads, equal_spacing) into level x level sub-quads,
// is displaced along z by a height field in the evaluation shader, bump-mapped in the pixel shader
// with the height field's normal map (GetNormals, sec. 14.1; its x, y scaled by the relief as sec. 9.2
// requires), coloured by a texture map and lit by three lights that circle slowly above it, so the
// bump detail shows as they move. The book uses a Yosemite depth map and satellite photo; here the
// height field is fractal noise (NoiseHeightField) and the texture a colour ramp of the same heights
// (valley green, rock brown, snow). The tessellation levels come from glPatchParameterfv's defaults,
// as the book sets them, so no control shader is needed; Display makes sec. 19.1's calls itself
// (glPatchParameterfv, glPatchParameteri(GL_PATCH_VERTICES, 4), glDrawArrays(GL_PATCHES, 0, 4)). The
// title bar shows the level and the triangles GL_PRIMITIVES_GENERATED counted (2 x level x level).
// Differs from the book: the bump's x, y scale by the map's relief, not heightScale, so flat keeps its bumps.
// Differs from the book: the normal map stores z as (n.z+1)/2, so BumpNormal decodes it as 2b-1.
// Differs from the book: fractal noise and a colour ramp of it stand in for the Yosemite depth map and photo.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <string>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Events.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ImageOps.h"
#include "abinitio/Texture.h"
#include "kit/TessScenes.h"

using namespace abinitio;

namespace {

// The book's no-op vertex shader: the evaluation shader makes every vertex.
const char *vertexShader = R"(
    #version 410 core
    void main() {
        gl_Position = vec4(0);
    }
)";

// Sec 19.1's evaluation shader: (u, v) spans the quad [-1,1]^2, displaced along z by the height field
// (read at level 0: there are no derivatives outside the pixel shader).
const char *tessEvalShader = R"(
    #version 410 core
    layout (quads, equal_spacing, ccw) in;
    uniform mat4 modelview, persp;
    uniform sampler2D heightField;
    uniform float heightScale = 0;
    out vec3 tePoint;
    out vec2 teUv;
    void main() {
        teUv = gl_TessCoord.st;
        vec3 p = vec3(-1+2*teUv.s, -1+2*teUv.t, 0);      // spans [-1,1]
        float height = textureLod(heightField, teUv, 0).r; // spans [0,1]
        p.z = heightScale*height;
        tePoint = (modelview*vec4(p, 1)).xyz;
        gl_Position = persp*vec4(tePoint, 1);
    }
)";

// Sec 19.1's pixel shader: the bump normal (GetNormals' encoding, made over the same [-1,1]^2 square,
// so scaling its x and y by the relief gives the normal of the surface the bump map depicts: the
// displaced one when bumpScale = heightScale, and still that one on the flat quad, where heightScale is
// 0 and would flatten the normal too), textured Phong shading summed over three eye-space lights,
// two-sided so the underside is lit as seen (the side from the triangle's facing: a bump normal tilted
// away from the eye on the upper side is still the upper side, and flipping it would blacken it).
const char *pixelShader = R"(
    #version 410 core
    in vec3 tePoint;
    in vec2 teUv;
    out vec4 pColor;
    uniform float bumpScale = 0;   // the relief of the bump map, independent of the displacement
    uniform mat4 modelview;
    uniform sampler2D bumpMap, textureMap;
    uniform bool useBump = true, lines = false;
    uniform vec3 lights[3];   // eye space
    uniform float a = .25, ks = .25, k = 30;
    vec3 BumpNormal(vec2 uv) {
        vec4 bumpV = texture(bumpMap, uv);
        return 2*bumpV.rgb-1;
    }
    void main() {
        if (lines) { pColor = vec4(1, 1, .4, 1); return; }
        vec3 b = useBump ? BumpNormal(teUv) : vec3(0, 0, 1);
        vec3 n = vec3(b.x*bumpScale, b.y*bumpScale, b.z);
        vec3 N = normalize((modelview*vec4(n, 0)).xyz);
        vec3 E = -normalize(tePoint);
        // The underside is where (u, v) turn clockwise on the screen (the patch is ccw seen from +z);
        // the face decides the side, not the bumped N. (gl_FrontFacing, the same test, breaks the
        // wireframe pass's lines on Mesa llvmpipe.)
        vec2 du = dFdx(teUv), dv = dFdy(teUv);
        if (du.s*dv.t-du.t*dv.s < 0) N = -N;
        vec3 color = texture(textureMap, teUv).rgb;
        float d = 0, s = 0;
        for (int i = 0; i < 3; i++) {
            vec3 L = normalize(lights[i]-tePoint), R = reflect(-L, N);
            d += max(0, dot(N, L))/2;
            s += ks*pow(max(0, dot(R, E)), k);
        }
        pColor = vec4(clamp((a+d)*color+s, 0, 1), 1);
    }
)";

constexpr int kMapSize = 256;         // height, normal and texture maps, pixels a side
constexpr int kMaxLevel = 64;         // GL_MAX_TESS_GEN_LEVEL is at least 64
constexpr int kDefaultLevel = 32;     // 2048 triangles: fine enough for the noise's larger hills
constexpr float kHeightScale = .45f;  // displacement of a height of 1, in the quad's units (it is 2 wide)
const vec3 kLights[3] = {{-2, 1, 2}, {2, 1.5f, 1.5f}, {0, -2.5f, 2}};  // world space, at time 0

// Colour of a height (0..1): valley green, then brown rock, then snow, blended smoothly.
vec3 Ramp(float h) {
    const vec3 green(.25f, .5f, .18f), brown(.5f, .38f, .25f), snow(.95f, .95f, .97f);
    float t1 = std::clamp((h - .35f) / .25f, 0.f, 1.f), t2 = std::clamp((h - .65f) / .15f, 0.f, 1.f);
    return lerp(lerp(green, brown, t1), snow, t2);
}

class TessTerrain : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, &tessEvalShader, nullptr, &pixelShader));
        if (!program) return Fail("cannot build the tessellation program");
        Image heights = NoiseHeightField(kMapSize, 4, 5, 19);
        // The texture: the ramp's colour of each pixel's height.
        Image colors(kMapSize, kMapSize);
        for (int y = 0; y < kMapSize; y++)
            for (int x = 0; x < kMapSize; x++) {
                vec3 c = Ramp(abinitio::Height(heights, x, y));
                uint8_t *p = colors.At(x, y);
                p[0] = uint8_t(255 * c.x), p[1] = uint8_t(255 * c.y), p[2] = uint8_t(255 * c.z), p[3] = 255;
            }
        heightField = LoadTexture(heights, 0);
        bumpMap = LoadTexture(GetNormals(heights, 1), 1);
        textureMap = LoadTexture(colors, 2);
        if (!heightField || !bumpMap || !textureMap) return Fail("cannot make the terrain's maps");
        // The height field ends at the quad's edges: clamp so the far edge does not read the near one.
        for (GLuint t : {heightField.Id(), bumpMap.Id(), textureMap.Id()}) {
            glBindTexture(GL_TEXTURE_2D, t);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        vao.Create();  // core profile draws need a vertex array, even with no attributes
        glBindVertexArray(0);
        query.Create();
        VariantChanged();
        return true;
    }
    // Each variant starts at the default level with its own displacement and line setting.
    void VariantChanged() override {
        wireframe = VariantIs("wireframe");
        level = wireframe ? kDefaultLevel / 2 : kDefaultLevel;  // coarser, so the lines stay apart
        useBump = true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double time) override {
        glClearColor(.55f, .7f, .9f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        // Flat displaces nothing but keeps the bump map's relief: fig. 19-2's flat, bump-mapped quad.
        SetUniform(program, "heightScale", VariantIs("flat") ? 0.f : kHeightScale);
        SetUniform(program, "bumpScale", kHeightScale);
        SetUniform(program, "heightField", 0);
        SetUniform(program, "bumpMap", 1);
        SetUniform(program, "textureMap", 2);
        SetUniform(program, "useBump", useBump);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, heightField);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, bumpMap);
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D, textureMap);
        glActiveTexture(GL_TEXTURE0);
        // The lights circle the z-axis (a tenth of a turn every two seconds), in eye space for the shader.
        mat4 spin = RotateZ(float(18 * time));
        vec3 eye[3];
        for (int i = 0; i < 3; i++) {
            vec4 h = camera.modelview * spin * vec4(kLights[i], 1);
            eye[i] = vec3(h.x, h.y, h.z);
        }
        SetUniform3v(program, "lights", 3, &eye[0].x);
        DrawPatch();
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    // The level keys (- and =, shift halves or doubles, kept in 1..64), W wireframe, B bump map.
    void Key(int key, int mods) override {
        bool shift = mods & ModShift;
        if (key == '-') level = shift ? level / 2 : level - 1;
        if (key == '=') level = shift ? level * 2 : level + 1;
        level = std::clamp(level, 1, kMaxLevel);
        if (key == 'W') wireframe = !wireframe;
        if (key == 'B') useBump = !useBump;
    }

private:
    // Sec 19.1's Display calls: the tessellation levels as patch defaults (so no control shader), then
    // one four-sided patch, its triangles counted for the status; again as lines for the wireframe.
    void DrawPatch() {
        float r = float(level);
        float outerLevels[] = {r, r, r, r}, innerLevels[] = {r, r};  // floats, but use is integer
        glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, outerLevels);
        glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, innerLevels);
        glPatchParameteri(GL_PATCH_VERTICES, 4);  // patch is four-sided
        vao.Bind();
        SetUniform(program, "lines", false);
        glBeginQuery(GL_PRIMITIVES_GENERATED, query);
        glDrawArrays(GL_PATCHES, 0, 4);  // draw one 4-sided patch
        glEndQuery(GL_PRIMITIVES_GENERATED);
        if (wireframe) {
            // The lines a little nearer than the surface they lie on, so the depth test keeps them.
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glEnable(GL_POLYGON_OFFSET_LINE);
            glPolygonOffset(-1, -1);
            SetUniform(program, "lines", true);
            glDrawArrays(GL_PATCHES, 0, 4);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glDisable(GL_POLYGON_OFFSET_LINE);
        }
        glBindVertexArray(0);
        GLuint triangles = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &triangles);
        status = "level " + std::to_string(level) + ": " + std::to_string(triangles) + " triangles";
    }

    Program program;
    VertexArray vao;
    Query query;
    int level = kDefaultLevel;
    Texture heightField, bumpMap, textureMap;
    bool wireframe = false, useBump = true;
    // Looking down on the terrain at 55 degrees from the front, the quad filling most of the window.
    Camera camera = kit::tess_scenes::TerrainCamera();
};

ABINITIO_DEMO(
    TessTerrain,
    {.id = "tess-terrain",
     .chapter = 19,
     .section = "19.1",
     .title = "Tessellation of a height field: displacement, bump and texture maps",
     .keys = "- / =: tessellation level down / up (shift: halve / double; 1..64); W: wireframe; B: bump "
             "map on/off; drag: rotate, shift-drag or right-drag: move; wheel: dolly",
     .variants = {{"flat",
                   "no displacement (heightScale 0): the flat quad, bump and texture mapped (fig. 19-2)"},
                  {"wireframe", "the tessellation's triangles (level 16) drawn over the terrain"}},
     .animates = true});

}  // namespace
