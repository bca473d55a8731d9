// Face.h — the smooth face of exercise 10.2 (demos/ch10_smooth_face.cpp spells out each step) as one
// call, for the demos that build on it (exercise 11.5 drags its lights over this face).
#pragma once
#include <string>
#include <vector>

#include "abinitio/Embedded.h"
#include "abinitio/MeshBasics.h"

namespace abinitio::kit {

// The digitized half face (demos/data/face.txt) reflected about x = 0 with its mid-line shared, sized
// to span +/-scale, with averaged vertex normals. False with why (naming the file and line) on bad data.
inline bool SmoothFace(std::vector<vec3> &points, std::vector<vec3> &normals, std::vector<int3> &triangles,
                       std::string &why, float scale = 1) {
    const char *text = EmbeddedText("face.txt");
    if (!text) return why = "face.txt is not embedded in this build", false;
    std::vector<int2> creases;
    if (!ReadFaceData(text, points, triangles, creases, &why)) return why = "face.txt " + why, false;
    ReflectHalf(points, triangles, 0, 1e-3f);
    SetUnitSize(points, scale);
    SetVertexNormals(points, triangles, normals);
    return true;
}

}  // namespace abinitio::kit
