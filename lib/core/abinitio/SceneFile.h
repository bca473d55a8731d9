// SceneFile.h: the scene file of the multiple-meshes exercise (book sec. 15.7: "save a scene, and read a
// scene"), and the ray-triangle picking it goes with. Pure CPU, no OpenGL, so it can be unit-tested.
// Format (text, one mesh a line, '#' comments and blank lines ignored):
//     abinitio-scene 1
//     "MESH PATH" "TEXTURE PATH"|- R G B  M00 M01 M02 M03 M10 ... M33
// paths quoted (\" and \\ escaped), colour in 0..1, toWorld's 16 numbers in row order.
// Write goes to a temporary file in the same folder and is renamed over the target, so the target is
// either the old scene or the whole new one, never half-written. Parse/Read never touch their output
// unless the whole file is good.
#pragma once
#include <string>
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio {

// One mesh of a scene, as saved: what to read and where it goes.
struct SceneEntry {
    std::string mesh;     // OBJ or STL path
    std::string texture;  // image path, "" for none
    vec3 color = vec3(1, 1, 1);
    mat4 toWorld;
    int line = 0;  // where Parse found it (for errors about it later); 0 when not parsed
};

class SceneFile {
public:
    static constexpr int kVersion = 1;
    // The text of a scene (the version header, then one line per entry).
    static std::string Format(const std::vector<SceneEntry> &entries);
    // Parses text read from file (named in errors): true and *entries replaced, or false with
    // *error "file:line: why" and *entries untouched.
    static bool Parse(const std::string &text, const std::string &file, std::vector<SceneEntry> *entries,
                      std::string *error);
    // Reads and parses a file; same contract as Parse (a missing file is "file: cannot open ...").
    static bool Read(const std::string &path, std::vector<SceneEntry> *entries, std::string *error);
    // Writes atomically (temporary file in the same folder, flushed, renamed over path); false with
    // *error naming the file, and any existing file at path left as it was.
    static bool Write(const std::string &path, const std::vector<SceneEntry> &entries, std::string *error);
    // $ABINITIO_SCENE, or "abinitio.scene" in the current folder.
    static std::string DefaultPath();
};

// Distance along the ray (origin, unit dir) to the nearest of the triangles, their points transformed
// by toWorld; negative when the ray misses them all (Moller-Trumbore, both faces count).
float RayMeshDistance(vec3 origin, vec3 dir, const std::vector<vec3> &points,
                      const std::vector<int3> &triangles, const mat4 &toWorld);

}  // namespace abinitio
