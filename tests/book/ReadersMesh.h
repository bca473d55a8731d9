// ReadersMesh.h: the class Mesh the reader writes in exercise 15.7 and extends in 22.2 (with transform,
// frameDown, children and the reader's class Frame), at global scope beside the book's headers, which
// put neither a Mesh nor a Frame there (the library's stay abinitio::Mesh and abinitio::Frame). One
// definition, shared by ch15_test and ch22_test, since a program has one class of a name.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "GLXtras.h"
#include "Mesh.h"
#include "Quaternion.h"
#include "VecMat.h"

using std::string;  // the book's code writes string and vector
using std::vector;

// Sec. 22.2: "it is convenient to represent a frame as separate origin, scale, and rotation components".
class Frame {
public:
    vec3 position;
    float scale;
    Quaternion orientation;
    Frame(vec3 position = vec3(), float scale = 1, Quaternion orientation = Quaternion())
        : position(position), scale(scale), orientation(orientation) {}
};

// Sec. 15.7, as printed (the <set ...> and <fill ...> placeholders, Mesh() and Draw() written here).
class Mesh {
public:
    Mesh();
    string filename;
    vector<int3> triangles;
    mat4 xform;        // object to world space
    GLuint vBufferId;  // bind for display
    void InitBuffer(char *fullpath, int id) {
        vector<vec3> points;
        vector<vec3> normals;
        vector<vec2> uvs;
        if (!ReadAsciiObj(fullpath, points, triangles, &normals, &uvs)) {
            printf("can't read %s\n", fullpath);  // the printed format string is lost ([?])
            return;
        }
        // < set vBufferId, filename >
        vBufferId = id;
        filename = fullpath;
        // < fill GPU vertex buffer >
        nPoints = (int)points.size();
        glBindBuffer(GL_ARRAY_BUFFER, vBufferId);
        int sizePts = nPoints * sizeof(vec3), sizeUvs = nPoints * sizeof(vec2);
        glBufferData(GL_ARRAY_BUFFER, 2 * sizePts + sizeUvs, NULL, GL_STATIC_DRAW);
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizePts, points.data());
        glBufferSubData(GL_ARRAY_BUFFER, sizePts, sizePts, normals.data());
        glBufferSubData(GL_ARRAY_BUFFER, 2 * sizePts, sizeUvs, uvs.data());
    }
    void Draw();
    // Sec. 22.2's extension: the transform (xform's successor), the frame on mouse-down, the children.
    mat4 transform;
    Frame frameDown;
    vector<Mesh *> children;
    // The application's: shader and view for Draw.
    GLuint program = 0;
    mat4 view;
    int nPoints = 0;
};

inline Mesh::Mesh() : vBufferId(0) {}

// Draws the triangles through the application's shader under view * xform.
inline void Mesh::Draw() {
    glBindBuffer(GL_ARRAY_BUFFER, vBufferId);
    VertexAttribPointer(program, "point", 3, 0, (void *)0);
    SetUniform(program, "view", view * xform);
    glDrawElements(GL_TRIANGLES, 3 * (int)triangles.size(), GL_UNSIGNED_INT, triangles.data());
}
