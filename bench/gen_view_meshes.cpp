// gen_view_meshes: writes the meshes that bench/compare_f3d.sh views with abinitio and f3d, into a
// folder given on the command line: torus.stl (a binary STL of 1,000,000 triangles) and torus.obj
// (an ASCII OBJ of about 200 MB: 1 M v/vt/vn vertices, 2 M triangles). A rippled torus, so both are
// closed surfaces (V-E+F = 0) with something to see in every pixel of the picture.
#include <cmath>
#include <cstdio>
#include <string>

#include "abinitio/MeshIO.h"

using namespace abinitio;

namespace {

// A torus of (nu + 1) x (nv + 1) grid points (the first and last row and column repeat, so the uvs
// can run 0..1), rippled along both circles; `weld` wraps the indices so the seams share points.
MeshData Torus(int nu, int nv, bool weld) {
    MeshData m;
    const float R = 1, r = .4f, pi = 3.14159265f;
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i <= nu; i++) {
            float u = 2 * pi * i / nu, v = 2 * pi * j / nv;
            float rr = r * (1 + .06f * std::sin(24 * u) * std::sin(9 * v));
            vec3 centre(R * std::cos(u), R * std::sin(u), 0);
            vec3 out(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
            m.points.push_back(centre + rr * out);
            m.normals.push_back(out);  // the unrippled normal: good enough for shading a benchmark
            m.uvs.push_back(vec2(float(i) / nu, float(j) / nv));
        }
    // the index of grid point (i, j); welded, column nu is column 0 and row nv is row 0
    auto at = [&](int i, int j) {
        if (weld) i %= nu, j %= nv;
        return j * (nu + 1) + i;
    };
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            m.triangles.push_back(int3(at(i, j), at(i + 1, j), at(i + 1, j + 1)));
            m.triangles.push_back(int3(at(i, j), at(i + 1, j + 1), at(i, j + 1)));
        }
    return m;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: gen_view_meshes DIR   (writes DIR/torus.stl and DIR/torus.obj)\n");
        return 2;
    }
    std::string dir = argv[1], error;
    MeshData stl = Torus(1000, 500, true);  // 2 * 1000 * 500 = 1,000,000 triangles
    if (!WriteSTL(dir + "/torus.stl", stl.points, stl.triangles, true, &error)) {
        std::fprintf(stderr, "gen_view_meshes: %s\n", error.c_str());
        return 1;
    }
    MeshData obj = Torus(999, 999, false);  // 1,000,000 v/vt/vn, 1,996,002 triangles, about 200 MB
    if (!WriteAsciiObj(dir + "/torus.obj", obj, &error)) {
        std::fprintf(stderr, "gen_view_meshes: %s\n", error.c_str());
        return 1;
    }
    return 0;
}
