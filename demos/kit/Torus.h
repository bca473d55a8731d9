// Torus.h: small procedural meshes for chapter 20's geometry-shader demos (a torus coarse enough
// that its triangles, outlines and normals can be told apart at a few hundred pixels).
#pragma once
#include <cmath>
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio::kit {

// A torus about the y axis (ring radius R, tube radius r): slices around the ring, stacks around the
// tube, exact unit normals, triangles counter-clockwise seen from outside, seams shared (closed mesh).
inline void Torus(int slices, int stacks, float R, float r, std::vector<vec3> &points,
                  std::vector<vec3> &normals, std::vector<int3> &triangles) {
    points.clear(), normals.clear(), triangles.clear();
    for (int i = 0; i < slices; i++)
        for (int j = 0; j < stacks; j++) {
            float a = 2 * float(M_PI) * i / slices, b = 2 * float(M_PI) * j / stacks;
            vec3 n(std::cos(b) * std::cos(a), std::sin(b), std::cos(b) * std::sin(a));
            points.push_back(vec3(R * std::cos(a), 0, R * std::sin(a)) + r * n);
            normals.push_back(n);
        }
    auto at = [&](int i, int j) { return (i % slices) * stacks + j % stacks; };
    for (int i = 0; i < slices; i++)
        for (int j = 0; j < stacks; j++) {
            int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            triangles.push_back(int3(a, d, c));
            triangles.push_back(int3(a, c, b));
        }
}

}  // namespace abinitio::kit
