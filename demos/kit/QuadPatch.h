// QuadPatch.h: chapter 19's one quad patch (sec 19.1) — its four corners come from gl_VertexID, so
// it needs no vertex buffer — tessellated at one level for every outer and inner edge (set as the
// patch defaults, so no control shader), drawn shaded and, if asked, as lines over the surface.
// The triangles made are counted with GL_PRIMITIVES_GENERATED for the demo's status line.
// The demos using it (tess-sphere, tess-shapes) supply the shaders; tess-terrain, the first, makes
// these calls itself, as sec. 19.1 shows them.
#pragma once
#include <algorithm>
#include <string>

#include "abinitio/Events.h"
#include "abinitio/GLObjects.h"

namespace abinitio::kit {

class QuadPatch {
public:
    static constexpr int kMaxLevel = 64;  // GL_MAX_TESS_GEN_LEVEL is at least 64
    int level;

    explicit QuadPatch(int level) : level(level) {}

    // Makes the (empty) vertex array and the query; call from Init.
    void Create() {
        vao.Create();  // core profile draws need a vertex array, even with no attributes
        glBindVertexArray(0);
        query.Create();
    }
    // Draws the patch with program (current); its bool uniform "lines" picks the line colour for the
    // wireframe pass. Returns e.g. "level 32: 2048 triangles", counted on the shaded pass.
    std::string Draw(GLuint program, bool wireframe) {
        float outer[] = {float(level), float(level), float(level), float(level)},
              inner[] = {float(level), float(level)};
        glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, outer);
        glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, inner);
        glPatchParameteri(GL_PATCH_VERTICES, 4);
        vao.Bind();
        SetUniform(program, "lines", false);
        glBeginQuery(GL_PRIMITIVES_GENERATED, query);
        glDrawArrays(GL_PATCHES, 0, 4);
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
        return "level " + std::to_string(level) + ": " + std::to_string(triangles) + " triangles";
    }
    // - and = lower and raise the level by one (with shift: halve, double), kept in 1..kMaxLevel.
    void Key(int key, int mods) {
        bool shift = mods & ModShift;
        if (key == '-') level = shift ? level / 2 : level - 1;
        if (key == '=') level = shift ? level * 2 : level + 1;
        level = std::clamp(level, 1, kMaxLevel);
    }

private:
    VertexArray vao;
    Query query;
};

}  // namespace abinitio::kit
