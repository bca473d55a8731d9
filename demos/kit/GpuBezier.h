// GpuBezier.h: what the chapter 19 Bézier demos share (secs 19.3, 19.5, 19.6) — a bicubic patch
// evaluated in the tessellation evaluation shader from 16 uniform control points (no vertex buffer:
// each patch is glDrawArrays(GL_PATCHES, 0, 4) of an empty vertex array), optionally over a sub-quad
// (uvOffset, uvScale) of the patch, with its resolution either fixed (glPatchParameterfv) or set per
// patch in a tessellation control shader from the screen-space length of the patch's boundary.
// Triangles drawn are counted with a GL_PRIMITIVES_GENERATED query.
// tess-patch, the first of them, makes sec. 19.3's calls itself, and bezier-lod sec. 19.5's sub-quad
// calls, as the book shows them (issue 7: the first demo of a technique keeps the book's calls).
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "abinitio/BezierPatch.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Texture.h"  // FindAsset

namespace abinitio::kit {

// The book's default control points (sec. 18.7): a grid in x, y with the boundary raised to z = .5.
inline BezierPatch DefaultGpuPatch() {
    const float vals[] = {-.75f, -.25f, .25f, .75f};
    BezierPatch b;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) b.p[i][j] = vec3(vals[i], vals[j], i % 3 == 0 || j % 3 == 0 ? .5f : 0);
    return b;
}

// Newell's teapot (assets/patches/teapot.bpt) turned y-up, centred and scaled to about 2.6 across,
// as chapter 18 shows it; false with *error if the file is missing or bad.
inline bool ReadGpuTeapot(std::vector<BezierPatch> &patches, std::string *error) {
    std::string file = FindAsset("patches/teapot.bpt");
    if (file.empty()) return *error = "assets/patches/teapot.bpt not found", false;
    if (!ReadBezierPatches(file, patches, error)) return false;
    for (BezierPatch &b : patches)
        for (auto &row : b.p)
            for (vec3 &q : row) q = .4f * vec3(q.x - .2f, q.z - 1.575f, -q.y);
    return true;
}

class GpuBezier {
public:
    // Builds the shader; lod adds the control shader that sets the levels from screen-space size.
    bool Init(bool withLod) {
        lod = withLod;
        // No attributes: the evaluation shader works from the uniform control points alone.
        const char *vs = R"(#version 410 core
            void main() { gl_Position = vec4(0); })";
        // Sec 19.6: outer levels from the pixel length of each boundary's control polygon (shared by
        // the neighbouring patch, so the two agree and no crack opens), inner levels the larger of the
        // two opposite outer levels.
        const char *tcs = R"(#version 410 core
            layout (vertices = 4) out;
            uniform vec3 pts[16];
            uniform mat4 modelview, persp;
            uniform vec2 viewSize;
            uniform float pixelsPerLevel = 8, minLevel = 2, maxLevel = 32;
            vec2 Screen(vec3 p) {
                vec4 h = persp * modelview * vec4(p, 1);
                return .5 * viewSize * h.xy / max(h.w, 1e-4);
            }
            float Level(int a, int b, int c, int d) {
                vec2 p0 = Screen(pts[a]), p1 = Screen(pts[b]), p2 = Screen(pts[c]), p3 = Screen(pts[d]);
                float pixels = distance(p0, p1) + distance(p1, p2) + distance(p2, p3);
                return clamp(pixels / pixelsPerLevel, minLevel, maxLevel);
            }
            void main() {
                if (gl_InvocationID == 0) {  // levels are per patch: set them once
                    gl_TessLevelOuter[0] = Level(0, 1, 2, 3);      // s = 0 (u = 0)
                    gl_TessLevelOuter[1] = Level(0, 4, 8, 12);     // t = 0 (v = 0)
                    gl_TessLevelOuter[2] = Level(12, 13, 14, 15);  // s = 1
                    gl_TessLevelOuter[3] = Level(3, 7, 11, 15);    // t = 1
                    gl_TessLevelInner[0] = max(gl_TessLevelOuter[1], gl_TessLevelOuter[3]);
                    gl_TessLevelInner[1] = max(gl_TessLevelOuter[0], gl_TessLevelOuter[2]);
                }
                gl_out[gl_InvocationID].gl_Position = vec4(0);
            })";
        // Sec 19.3: four curves in s give the control points of a curve in t (and vice versa for the
        // s tangent); pts[4 * i + j] is p[i][j], i along s. Where a boundary collapses to a point
        // (the teapot's lid and bottom) the cross product vanishes: take the normal a step inside.
        const char *tes = R"(#version 410 core
            layout (quads, equal_spacing, ccw) in;
            uniform vec3 pts[16];
            uniform mat4 modelview, persp;
            uniform vec2 uvOffset = vec2(0, 0);
            uniform float uvScale = 1;
            centroid out vec3 tePoint, teNormal;
            out vec2 teUv;
            vec3 BezPoint(float t, vec3 b1, vec3 b2, vec3 b3, vec3 b4) {
                float t2 = t * t, t3 = t * t2, T = 1 - t, T2 = T * T, T3 = T * T2;
                return T3 * b1 + 3 * t * T2 * b2 + 3 * t2 * T * b3 + t3 * b4;
            }
            vec3 BezTangent(float t, vec3 b1, vec3 b2, vec3 b3, vec3 b4) {
                float t2 = t * t;
                return (-3 * t2 + 6 * t - 3) * b1 + (9 * t2 - 12 * t + 3) * b2 + (6 * t - 9 * t2) * b3 + 3 * t2 * b4;
            }
            void Eval(vec2 st, out vec3 p, out vec3 n) {
                vec3 scurve[4], tcurve[4];
                for (int k = 0; k < 4; k++) {
                    scurve[k] = BezPoint(st.s, pts[k], pts[4 + k], pts[8 + k], pts[12 + k]);
                    tcurve[k] = BezPoint(st.t, pts[4 * k], pts[4 * k + 1], pts[4 * k + 2], pts[4 * k + 3]);
                }
                p = BezPoint(st.t, scurve[0], scurve[1], scurve[2], scurve[3]);
                vec3 dt = BezTangent(st.t, scurve[0], scurve[1], scurve[2], scurve[3]);
                vec3 ds = BezTangent(st.s, tcurve[0], tcurve[1], tcurve[2], tcurve[3]);
                n = cross(ds, dt);
            }
            void main() {
                vec2 st = uvOffset + uvScale * gl_TessCoord.st;
                vec3 p, n, q;
                Eval(st, p, n);
                if (dot(n, n) < 1e-12) Eval(mix(st, vec2(.5), .01), q, n);
                teUv = st;
                tePoint = (modelview * vec4(p, 1)).xyz;
                teNormal = (modelview * vec4(normalize(n), 0)).xyz;
                gl_Position = persp * vec4(tePoint, 1);
            })";
        // Two-sided Phong (a patch has no inside); unlit for wireframe overlays.
        const char *ps = R"(#version 410 core
            centroid in vec3 tePoint, teNormal;
            in vec2 teUv;
            out vec4 pColor;
            uniform vec3 color = vec3(.25, .45, .95);
            uniform bool lit = true;
            void main() {
                if (!lit) { pColor = vec4(color, 1); return; }
                vec3 N = normalize(teNormal), L = normalize(vec3(-1, 2, 4) - tePoint), E = normalize(-tePoint);
                if (dot(N, E) < 0) N = -N;
                float d = max(0, dot(N, L)), s = .25 * pow(max(0, dot(reflect(-L, N), E)), 40);
                pColor = vec4(min(vec3(1), (.2 + .75 * d) * color + s), 1);
            })";
        program.Reset(LinkProgramViaCode(&vs, lod ? &tcs : nullptr, &tes, nullptr, &ps));
        query.Create();
        vao.Create();
        return program.Id() != 0;
    }
    // Makes the shader current with this view; level is the fixed resolution (without a control shader).
    void Use(const mat4 &modelview, const mat4 &persp, int width, int height, float level) {
        glUseProgram(program);
        vao.Bind();
        glPatchParameteri(GL_PATCH_VERTICES, 4);
        float outer[] = {level, level, level, level}, inner[] = {level, level};
        glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, outer);
        glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, inner);
        SetUniform(program, "modelview", modelview);
        SetUniform(program, "persp", persp);
        if (lod) SetUniform(program, "viewSize", vec2(float(width), float(height)));
        SubQuad(vec2(0, 0), 1);
    }
    // Sec 19.5: the evaluation covers (s, t) in uvOffset + uvScale [0, 1]^2.
    void SubQuad(vec2 uvOffset, float uvScale) {
        SetUniform(program, "uvOffset", uvOffset);
        SetUniform(program, "uvScale", uvScale);
    }
    // Shaded (lit) or flat colour (for wireframes drawn with glPolygonMode).
    void Color(vec3 color, bool lit = true) {
        SetUniform(program, "color", color);
        SetUniform(program, "lit", lit);
    }
    // One patch from its 16 control points.
    void Draw(const BezierPatch &b) {
        SetUniform3v(program, "pts", 16, &b.p[0][0].x);
        glDrawArrays(GL_PATCHES, 0, 4);
    }
    // Counting: triangles the tessellator made between Begin and End.
    void BeginCount() { glBeginQuery(GL_PRIMITIVES_GENERATED, query); }
    GLuint EndCount() {
        glEndQuery(GL_PRIMITIVES_GENERATED);
        GLuint n = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
        return n;
    }
    Program program;

private:
    VertexArray vao;
    Query query;
    bool lod = false;  // the control shader sets the levels
};

}  // namespace abinitio::kit
