// RaytraceScene.h: the raytrace demo's room (secs 3.2-3.3, figure 3-5) — the eye, the light, the
// walls, the spheres and how they move — in one place, so its probes look where it draws.
#pragma once
#include <cmath>

#include "abinitio/VecMat.h"

namespace abinitio::kit::raytrace_scene {

// The eye, the direction toward the screen's centre and the vertical field of view in degrees.
inline const vec3 kViewPoint(0, 1.9f, -2.9f), kViewDirection(0, -.7f, 1);
constexpr float kFieldOfView = 58;
// One light, six walls (a cube of side 6; each plane's normal faces into the room).
inline const vec3 kLight(.9f, 2.5f, -.4f);
inline const vec4 kPlanes[6] = {vec4(1, 0, 0, 3),  vec4(-1, 0, 0, 3), vec4(0, 1, 0, 3),
                                vec4(0, -1, 0, 3), vec4(0, 0, -1, 3), vec4(0, 0, 1, 3)};
// Three spheres (centre, radius). The middle one (the mirror) stands on the axis through the
// centre of mass, so the outer two circle it; they are far enough from that axis to clear it at
// any height, which lets it bounce.
inline const vec4 kSpheres[3] = {vec4(-1.6f, -1.3f, .9f, .55f), vec4(0, -1.0f, .8f, .95f),
                                 vec4(1.6f, -1.6f, .7f, .45f)};
constexpr int kMirror = 1, kPurple = 2;  // which sphere is the mirror, which the purple one
constexpr float kFloorY = -3, kBounceHeight = 2.3f, kBouncePeriod = 1.3f;  // period: floor to floor, s

// The spheres at this time: revolved about their centre of mass (about y) at 60 degrees per
// second, or, bouncing, the middle one dropped onto the floor repeatedly instead.
inline void MoveSpheres(double time, bool bounce, vec4 moved[3]) {
    vec4 ave = (kSpheres[0] + kSpheres[1] + kSpheres[2]) / 3;
    vec3 com(ave.x, ave.y, ave.z);
    float a = float(-60 * time * 3.14159265358979 / 180), c = std::cos(a), s = std::sin(a);
    for (int i = 0; i < 3; i++) {
        // move the origin to the centre of mass, rotate, move back
        vec3 q = vec3(kSpheres[i].x, kSpheres[i].y, kSpheres[i].z) - com;
        vec3 xq = vec3(q.x * c - q.z * s, q.y, q.x * s + q.z * c) + com;
        moved[i] = vec4(xq.x, xq.y, xq.z, kSpheres[i].w);
    }
    if (bounce) {
        // A parabola in each period, as under gravity: it leaves the floor, rises, falls back.
        double u = std::fmod(time, kBouncePeriod) / kBouncePeriod;
        float r = kSpheres[kMirror].w;
        moved[kMirror] = vec4(kSpheres[kMirror].x, kFloorY + r + kBounceHeight * float(4 * u * (1 - u)),
                              kSpheres[kMirror].z, r);
    }
}

}  // namespace abinitio::kit::raytrace_scene
