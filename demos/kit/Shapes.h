// Shapes.h — simple generated meshes for the chapter 21-22 demos (boxes, spheres, cylinders), so
// articulated figures and bouncing balls need no model files. Each returns points and
// counter-clockwise triangles for Mesh::Set (which computes the vertex normals).
#pragma once
#include <cmath>
#include <vector>

#include "abinitio/VecMat.h"

namespace abinitio::kit::shapes {

struct Geometry {
    std::vector<vec3> points;
    std::vector<int3> triangles;
};

// An axis-aligned box from lo to hi: 8 shared corners, so draw it faceted (MeshStyle::faceted).
inline Geometry Box(vec3 lo, vec3 hi) {
    Geometry g;
    for (int i = 0; i < 8; i++)
        g.points.push_back(vec3(i & 4 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 1 ? hi.z : lo.z));
    // The faces x-, x+, y-, y+, z-, z+ as corner quads, wound counter-clockwise seen from outside.
    const int q[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (auto &f : q) {
        g.triangles.push_back(int3(f[0], f[1], f[2]));
        g.triangles.push_back(int3(f[0], f[2], f[3]));
    }
    return g;
}

// A sphere of the given radius about the origin, as a latitude-longitude grid.
inline Geometry Sphere(float radius = 1, int slices = 32, int stacks = 16) {
    Geometry g;
    for (int j = 0; j <= stacks; j++) {
        float phi = Pi * j / stacks;  // 0 at the north pole
        for (int i = 0; i <= slices; i++) {
            float theta = 2 * Pi * i / slices;
            g.points.push_back(radius * vec3(std::sin(phi) * std::cos(theta), std::cos(phi),
                                             -std::sin(phi) * std::sin(theta)));
        }
    }
    for (int j = 0; j < stacks; j++)
        for (int i = 0; i < slices; i++) {
            int a = j * (slices + 1) + i, b = a + slices + 1;
            g.triangles.push_back(int3(a, b, b + 1));
            g.triangles.push_back(int3(a, b + 1, a + 1));
        }
    return g;
}

// A closed cylinder of the given radius along +y from y0 to y1 (caps have their own points so
// their normals stay flat).
inline Geometry Cylinder(float radius, float y0, float y1, int slices = 24) {
    Geometry g;
    for (int i = 0; i <= slices; i++) {
        float theta = 2 * Pi * i / slices;
        vec3 p(radius * std::cos(theta), 0, -radius * std::sin(theta));
        g.points.push_back(vec3(p.x, y0, p.z));
        g.points.push_back(vec3(p.x, y1, p.z));
    }
    for (int i = 0; i < slices; i++) {
        int a = 2 * i;
        g.triangles.push_back(int3(a, a + 2, a + 3));
        g.triangles.push_back(int3(a, a + 3, a + 1));
    }
    for (int cap = 0; cap < 2; cap++) {
        float y = cap ? y1 : y0;
        int centre = int(g.points.size());
        g.points.push_back(vec3(0, y, 0));
        for (int i = 0; i <= slices; i++) {
            float theta = 2 * Pi * i / slices;
            g.points.push_back(vec3(radius * std::cos(theta), y, -radius * std::sin(theta)));
        }
        for (int i = 0; i < slices; i++) {
            int a = centre + 1 + i;
            if (cap)
                g.triangles.push_back(int3(centre, a, a + 1));
            else
                g.triangles.push_back(int3(centre, a + 1, a));
        }
    }
    return g;
}

}  // namespace abinitio::kit::shapes
