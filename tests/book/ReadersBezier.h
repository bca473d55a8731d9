// ReadersBezier.h: the class Bezier the reader writes in exercise 16.8 and augments in 17.4, at global
// scope beside the book's headers (the library's class stays abinitio::Bezier). One definition, shared
// by ch16_test and ch17_test, since a program has one class of a name.
#pragma once
#include "Bezier.h"
#include "Draw.h"
#include "VecMat.h"
#include "Widgets.h"

// Sec. 16.8: the stub's class Bezier, its bodies completed by the reader (the library's class stays
// abinitio::Bezier, so this one is the only Bezier in the global namespace).
class Bezier {
public:
    vec3 p[4];
    Bezier(vec3 b1, vec3 b2, vec3 b3, vec3 b4) : p{b1, b2, b3, b4} {}
    // equation 16-1
    vec3 Point(float t) {
        float t2 = t * t, t3 = t * t2;
        return (-t3 + 3 * t2 - 3 * t + 1) * p[0] + (3 * t3 - 6 * t2 + 3 * t) * p[1] +
               (-3 * t3 + 3 * t2) * p[2] + t3 * p[3];
    }
    // The control point within 10 pixels of (x, y) under view in a w x h window, or -1.
    int PickPoint(int x, int y, mat4 view, int w, int h) {
        for (int i = 0; i < 4; i++)
            if (ScreenD(x, y, p[i], view, w, h) < 10) return i;
        return -1;
    }
    // Sec. 17.4: augmented with a reference frame (the bodies of Velocity, Acceleration and Curvature
    // are the reader's; Frame is printed).
    vec3 Velocity(float t) { return BezierTangent(t, p[0], p[1], p[2], p[3]); }
    vec3 Acceleration(float t) {
        return (-6 * t + 6) * p[0] + (18 * t - 12) * p[1] + (-18 * t + 6) * p[2] + 6 * t * p[3];
    }
    vec3 Curvature(float t) {
        vec3 v = Velocity(t), N = cross(v, Acceleration(t));
        return cross(N, v);
    }
    mat4 Frame(float t) {
        vec3 p = Point(t), v = Velocity(t), n = normalize(Curvature(t));
        vec3 b = normalize(cross(v, n));
        mat4 m;                        // defaults to identity
        for (int i = 0; i < 3; i++) {  // set reference frame
            m[i][0] = v[i];
            m[i][1] = n[i];
            m[i][2] = b[i];
            m[i][3] = p[i];
        }
        return m;
    }
    void Draw(mat4 view) {
        UseDrawShader(view);
        for (int k = 0; k < 20; k++) Line(Point(k / 20.f), Point((k + 1) / 20.f), 3, vec3(1, 1, 1));
        for (int i = 0; i < 4; i++) Disk(p[i], 9, vec3(1, 0, 0));
    }
};
