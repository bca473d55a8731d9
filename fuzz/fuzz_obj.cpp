// libFuzzer harness: the OBJ reader, with every attribute asked for; indices must be in range.
#include "FuzzInput.h"
#include "abinitio/MeshIO.h"

using namespace abinitio;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    std::string path = fuzz::InputFile(data, size, ".obj"), error;
    std::vector<vec3> points, normals;
    std::vector<vec2> uvs;
    std::vector<int3> triangles;
    ObjInfo info;
    if (!ReadAsciiObj(path, points, triangles, &normals, &uvs, &error, &info)) {
        fuzz::Check(!error.empty(), "failed without a message");
        return 0;
    }
    for (const int3 &t : triangles)
        for (int i = 0; i < 3; i++)
            fuzz::Check(t[i] >= 0 && size_t(t[i]) < points.size(), "index out of range");
    fuzz::Check(normals.empty() || normals.size() == points.size(), "normals not one per point");
    fuzz::Check(uvs.empty() || uvs.size() == points.size(), "uvs not one per point");
    return 0;
}
