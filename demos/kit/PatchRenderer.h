// PatchRenderer.h: what the chapter 18 demos share — a vertex buffer of patch quadrilaterals filled
// through glMapBuffer (the book's SetVertices, sec. 18.7: 4 vertices per quad, point then normal),
// drawn shaded as triangles (core profile has no GL_QUADS: an element buffer splits each quad) or as
// one GL_LINE_LOOP per quad, with a small two-sided Phong shader.
#pragma once
#include <functional>
#include <vector>

#include "abinitio/GLObjects.h"
#include "abinitio/VecMat.h"

namespace abinitio::kit {

class PatchRenderer {
public:
    // Point and normal at (s, t) of one patch.
    using Evaluator = std::function<void(float s, float t, vec3 &point, vec3 &normal)>;
    // Builds the shader; false if it does not compile.
    bool Init() {
        const char *vs = R"(#version 410 core
            in vec3 point, normal;
            centroid out vec3 vPoint, vNormal;
            uniform mat4 modelview, persp;
            void main() {
                vPoint = (modelview * vec4(point, 1)).xyz;
                vNormal = (modelview * vec4(normal, 0)).xyz;
                gl_Position = persp * vec4(vPoint, 1);
            })";
        // Two-sided: a patch has no inside, so the side facing the eye is lit (abs of N.L).
        const char *ps = R"(#version 410 core
            centroid in vec3 vPoint, vNormal;
            out vec4 pColor;
            uniform vec3 color = vec3(.25, .45, .95);
            uniform bool lit = true;
            void main() {
                if (!lit) { pColor = vec4(color, 1); return; }
                vec3 N = normalize(vNormal), L = normalize(vec3(-1, 2, 4) - vPoint), E = normalize(-vPoint);
                if (dot(N, E) < 0) N = -N;
                float d = max(0, dot(N, L));
                float s = .25 * pow(max(0, dot(reflect(-L, N), E)), 40);
                pColor = vec4(clamp((.25 + .75 * d) * color + s, 0, 1), 1);
            })";
        program.Reset(LinkProgramViaCode(&vs, &ps));
        if (!program) return false;
        vao.Create();
        vbo.Create();
        ebo.Create();
        glBindVertexArray(0);
        return true;
    }
    // Writes res x res quads of each patch straight into GPU memory through glMapBuffer (not from
    // within Display, where the GPU may still be reading the buffer). The buffer is (re)allocated
    // when it has the wrong size, the book's init.
    void SetVertices(const std::vector<Evaluator> &patches, int res) {
        this->res = res;
        nPatches = int(patches.size());
        int nQuads = nPatches * res * res;
        vao.Bind();
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        if (nQuads != capacity) {
            capacity = nQuads;
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(2 * 4 * nQuads * sizeof(vec3)), nullptr, GL_STATIC_DRAW);
            // each quad a, b, c, d as triangles a b c and a c d
            std::vector<GLuint> elements;
            for (GLuint q = 0; q < GLuint(nQuads); q++)
                for (GLuint k : {0u, 1u, 2u, 0u, 2u, 3u}) elements.push_back(4 * q + k);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(elements.size() * sizeof(GLuint)),
                         elements.data(), GL_STATIC_DRAW);
            VertexAttribPointer(program, "point", 3, 2 * sizeof(vec3), size_t(0));
            VertexAttribPointer(program, "normal", 3, 2 * sizeof(vec3), sizeof(vec3));
            firsts.resize(nQuads), counts.assign(nQuads, 4);
            for (int q = 0; q < nQuads; q++) firsts[q] = 4 * q;
        }
        if (nQuads == 0) return glBindVertexArray(0);
        vec3 *v = static_cast<vec3 *>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
        if (v) {
            for (const Evaluator &patch : patches)
                for (int i = 0; i < res; i++) {
                    float s0 = float(i) / res, s1 = float(i + 1) / res;
                    for (int j = 0; j < res; j++) {
                        float t0 = float(j) / res, t1 = float(j + 1) / res;
                        patch(s0, t0, v[0], v[1]), v += 2;
                        patch(s1, t0, v[0], v[1]), v += 2;
                        patch(s1, t1, v[0], v[1]), v += 2;
                        patch(s0, t1, v[0], v[1]), v += 2;
                    }
                }
            glUnmapBuffer(GL_ARRAY_BUFFER);
        }
        glBindVertexArray(0);
    }
    // Sets the view for the following draws.
    void Use(const mat4 &modelview, const mat4 &persp) {
        glUseProgram(program);
        SetUniform(program, "modelview", modelview);
        SetUniform(program, "persp", persp);
    }
    // Patch k shaded (lit) or as one line loop per quad (unlit), in color; k = -1 draws all patches.
    void Draw(int k, vec3 color, bool lines) {
        if (nPatches == 0) return;
        int perPatch = res * res, first = k < 0 ? 0 : k * perPatch,
            n = k < 0 ? nPatches * perPatch : perPatch;
        glUseProgram(program);
        SetUniform(program, "color", color);
        SetUniform(program, "lit", !lines);
        vao.Bind();
        if (lines)
            glMultiDrawArrays(GL_LINE_LOOP, firsts.data() + first, counts.data() + first, n);
        else
            glDrawElements(GL_TRIANGLES, 6 * n, GL_UNSIGNED_INT, (void *)(6 * first * sizeof(GLuint)));
        glBindVertexArray(0);
    }

private:
    Program program;
    VertexArray vao;
    Buffer vbo, ebo;
    int res = 0, nPatches = 0, capacity = -1;
    std::vector<GLint> firsts;
    std::vector<GLsizei> counts;
};

}  // namespace abinitio::kit
