// ch19_tess_sphere.cpp — Tessellation of a Sphere (book section 19.2)
// One quad patch tessellated (quads, equal_spacing) and mapped by the evaluation shader from (u, v)
// to longitude and latitude on a unit sphere: a mountainous Earth. NASA's elevation map displaces
// each vertex along its normal (at tessellation resolution), and, at pixel resolution, the same map's
// normal map (GetNormals, sec. 14.1) bumps the shading normal in the sphere's east/north frame while
// NASA's Blue Marble colours it (figures 19-4 and 19-5). The displacement is exaggerated so the
// Himalaya and Andes rise above the silhouette. The globe turns (west to east) about its tilted axis,
// lit by a sun at the upper left. The title bar shows the level and the triangles counted by
// GL_PRIMITIVES_GENERATED (2 x level x level for the one patch).
// Differs from the book: the displacement is exaggerated, so the Himalaya and Andes rise above the outline.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <string>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ImageOps.h"
#include "abinitio/Texture.h"
#include "kit/QuadPatch.h"
#include "kit/TessScenes.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// The book's no-op vertex shader: the evaluation shader makes every vertex.
const char *vertexShader = R"(
    #version 410 core
    void main() {
        gl_Position = vec4(0);
    }
)";

// Sec 19.2's evaluation shader: u is longitude, v latitude (v = 0 the south pole, as the maps' rows
// run bottom-up); z = -c sin(a) so the map reads west to east seen from outside, not mirrored. The
// point moves out along the normal by displaceScale times the elevation; the east and north tangents
// go to the pixel shader for the bump map's frame.
const char *tessEvalShader = R"(
    #version 410 core
    layout (quads, equal_spacing, ccw) in;
    uniform mat4 modelview, persp;
    uniform sampler2D heightField;
    uniform float displaceScale = 0;
    centroid out vec3 tePoint, teNormal, teEast, teNorth;
    out vec2 teUv;
    void main() {
        teUv = gl_TessCoord.st;
        float u = teUv.s, v = teUv.t;                 // longitude, latitude
        float pi = 3.141592, e = -pi/2+pi*v;          // elevation
        float y = sin(e), a = 2*pi*u, c = cos(e), x = c*cos(a), z = -c*sin(a);
        vec3 n = vec3(x, y, z);                       // for the unit sphere, normal = position
        vec3 east = vec3(-sin(a), 0, -cos(a)), north = vec3(-y*cos(a), c, y*sin(a));
        float height = textureLod(heightField, teUv, 0).r;
        vec3 p = (1+displaceScale*height)*n;
        tePoint = (modelview*vec4(p, 1)).xyz;
        teNormal = (modelview*vec4(n, 0)).xyz;
        teEast = (modelview*vec4(east, 0)).xyz;
        teNorth = (modelview*vec4(north, 0)).xyz;
        gl_Position = persp*vec4(tePoint, 1);
    }
)";

// Texture colour, shaded by a sun with the bump map's normal (its x along east, y along north).
const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 tePoint, teNormal, teEast, teNorth;
    in vec2 teUv;
    out vec4 pColor;
    uniform sampler2D textureMap, bumpMap;
    uniform bool useBump = true, lines = false;
    uniform vec3 light;   // eye space
    uniform float a = .22, ks = .3, k = 40;
    void main() {
        if (lines) { pColor = vec4(1, 1, .4, 1); return; }
        vec3 N = normalize(teNormal);
        if (useBump) {
            vec3 b = 2*texture(bumpMap, teUv).rgb-1;
            N = normalize(b.x*normalize(teEast)+b.y*normalize(teNorth)+b.z*N);
        }
        vec3 L = normalize(light-tePoint), E = -normalize(tePoint), R = reflect(-L, N);
        float d = max(0, dot(N, L)), s = ks*pow(max(0, dot(R, E)), k);
        vec3 color = texture(textureMap, teUv).rgb;
        pColor = vec4(clamp((a+d)*color+s*vec3(.8, .85, 1), 0, 1), 1);
    }
)";

constexpr int kDefaultLevel = 48;       // 4608 triangles: a smooth limb, mountains resolved
constexpr float kDisplaceScale = .08f;  // an elevation of 1 (the highest) raises the ground by 8%
constexpr float kBumpIncline = .04f;    // GetNormals' height scale: the relief's slopes, not its height
constexpr float kAxisTilt = 23.4f;      // degrees, as the Earth's
constexpr float kTurnRate = 20;         // degrees per second
const vec3 kSun(-6, 4, 6);              // eye space: upper left, in front

class TessSphere : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, &tessEvalShader, nullptr, &pixelShader));
        if (!program) return Fail("cannot build the tessellation program");
        std::string heightFile = FindAsset("textures/earth/srtm_ramp2.world.5400x2700.jpg"), error;
        std::string colorFile = FindAsset("textures/earth/land_shallow_topo_2048.jpg");
        Image heights;
        if (heightFile.empty() || !ReadImage(heightFile, heights, &error))
            return Fail("cannot read the Earth's elevation map: " +
                        (error.empty() ? "missing asset" : error));
        if (colorFile.empty() || !ReadTexture(colorFile, textureMap, 0, true, &error))
            return Fail("cannot read the Earth's texture map: " + (error.empty() ? "missing asset" : error));
        heightField = LoadTexture(heights, 1);
        bumpMap = LoadTexture(GetNormals(heights, kBumpIncline), 2);
        if (!heightField || !bumpMap) return Fail("cannot make the Earth's maps");
        patch.Create();
        VariantChanged();
        return true;
    }
    // Each variant starts at the default level with its own maps and line setting.
    void VariantChanged() override {
        bool plain = VariantIs("texture");
        displace = !plain;
        useBump = !plain;
        wireframe = VariantIs("wireframe");
        patch.level = wireframe ? kDefaultLevel / 2 : kDefaultLevel;  // coarser, so the lines stay apart
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double time) override {
        glClearColor(.3f, .3f, .35f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        // The globe's axis tilted toward the upper right, and its turn.
        mat4 model = RotateZ(-kAxisTilt) * RotateY(float(kTurnRate * time));
        SetUniform(program, "modelview", camera.modelview * model);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "displaceScale", displace ? kDisplaceScale : 0.f);
        SetUniform(program, "useBump", useBump);
        SetUniform(program, "light", kSun);
        SetUniform(program, "textureMap", 0);
        SetUniform(program, "heightField", 1);
        SetUniform(program, "bumpMap", 2);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, textureMap);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, heightField);
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D, bumpMap);
        glActiveTexture(GL_TEXTURE0);
        status = patch.Draw(program, wireframe);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    // The level keys (- and =, shift halves or doubles), D displacement, B bump map, W wireframe.
    void Key(int key, int mods) override {
        patch.Key(key, mods);
        if (key == 'D') displace = !displace;
        if (key == 'B') useBump = !useBump;
        if (key == 'W') wireframe = !wireframe;
    }

private:
    Program program;
    QuadPatch patch{kDefaultLevel};
    Texture textureMap, heightField, bumpMap;
    bool displace = true, useBump = true, wireframe = false;
    // Head on, the globe (radius 1, up to 1.08 displaced) filling about three quarters of the height.
    Camera camera = kit::tess_scenes::SphereCamera();
};

ABINITIO_DEMO(
    TessSphere,
    {.id = "tess-sphere",
     .chapter = 19,
     .section = "19.2",
     .title = "Tessellation of a sphere: a mountainous Earth (texture, displacement, bump)",
     .keys = "- / =: tessellation level down / up (shift: halve / double; 1..64); D: displacement; B: bump "
             "map; W: wireframe; drag: rotate, shift-drag or right-drag: move; wheel: dolly",
     .variants = {{"texture", "figure 19-5 left: the texture-mapped globe only, no displacement, no bump"},
                  {"wireframe", "the tessellation's triangles (level 24) drawn over the globe"}},
     .animates = true});

}  // namespace
