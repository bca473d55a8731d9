// libFuzzer harness: the STL reader (ASCII and binary), as triangle soup and as an indexed mesh.
#include "FuzzInput.h"
#include "abinitio/MeshIO.h"

using namespace abinitio;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    std::string path = fuzz::InputFile(data, size, ".stl"), error;
    std::vector<vec3> points, normals;
    if (ReadSTL(path, points, normals, &error))
        fuzz::Check(points.size() == normals.size() && points.size() % 3 == 0, "soup not whole triangles");
    else
        fuzz::Check(!error.empty(), "failed without a message");
    std::vector<int3> triangles;
    points.clear();
    if (ReadSTL(path, points, triangles, &error)) {
        for (const int3 &t : triangles)
            for (int i = 0; i < 3; i++)
                fuzz::Check(t[i] >= 0 && size_t(t[i]) < points.size(), "index out of range");
    }
    return 0;
}
