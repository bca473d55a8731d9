// Chapter 15 (mesh from file): the book's printed library calls, through its own headers and without
// a namespace, compile and do what the text says; and the class Mesh the reader writes (15.7) compiles
// beside all the book's headers, as a student's program has it (with `using namespace std;`).
//   15.1  ReadSTL "fills a dynamic array of vertices" (named, not printed with arguments): every three
//         points a triangle, each with its facet's normal
//   15.5  ReadAsciiObj(filename, points, triangles, &normals, &uvs): "&uvs is passed as the last argument"
//   15.6  SetAxes (Transpose, mat3, Invert, normalize, int3 t.i1); textureName = LoadTexture(
//         textureFilename, textureUnit); stbi_load, GetNormals(depthPixels, w, h), LoadTexture(
//         normalPixels, normalUnit), delete [] normalPixels; SetUniform(shaderId, "textureMap",
//         textureUnit); VertexAttribPointer(program, "uaxis", 3, 0, (void *)(2*sizePts+sizeTex))
//   15.7  class Mesh { filename, triangles, xform, vBufferId, InitBuffer(char *fullpath, int id),
//         Draw() } calling ReadAsciiObj, moved with the library's Mover
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

// Every book header, so that the reader's class Mesh below also shows none of them has one.
#include "Arcball.h"
#include "Bezier.h"
#include "BookCanvas.h"
#include "Camera.h"
#include "Draw.h"
#include "GLXtras.h"
#include "Magnifier.h"
#include "Mesh.h"
#include "Misc.h"
#include "Numbers.h"
#include "Quaternion.h"
#include "ReadersMesh.h"
#include "Text.h"
#include "VecMat.h"
#include "Widgets.h"

#if __has_include(<stb_image_write.h>)
#include <stb_image_write.h>
#else
#include <stb/stb_image_write.h>
#endif

using namespace std;  // as the book's programs write string and vector

// A unit square in z = 0 of two triangles, with normals (+z) and uvs (x, y), as an OBJ file.
static string SquareObjFile() {
    vector<vec3> points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    vector<vec3> normals(4, vec3(0, 0, 1));
    vector<vec2> uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    vector<int3> triangles = {{0, 1, 2}, {0, 2, 3}};
    string file = bookcanvas::TempPath("ch15_square.obj");
    EXPECT_TRUE(WriteAsciiObj(file, points, triangles, &normals, &uvs));
    return file;
}

namespace {

const char *meshVertex = R"(
    #version 410 core
    in vec3 point;
    uniform mat4 view;
    void main() { gl_Position = view*vec4(point, 1); }
)";
const char *meshPixel = R"(
    #version 410 core
    out vec4 pColor;
    void main() { pColor = vec4(1, 1, 0, 1); }
)";

// Sec. 15.1: ReadSTL fills dynamic arrays, three points a triangle, each with the facet's normal.
TEST(BookCh15, ReadStlFacets) {
    vector<vec3> square = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    vector<int3> faces = {{0, 1, 2}, {0, 2, 3}};
    string filename = bookcanvas::TempPath("ch15_square.stl");
    ASSERT_TRUE(WriteSTL(filename, square, faces));
    vector<vec3> points, normals;
    ASSERT_TRUE(ReadSTL(filename, points, normals));
    EXPECT_EQ(points.size(), 6u) << "2 triangles, 6 buffered vertices";
    ASSERT_EQ(normals.size(), points.size());
    for (vec3 n : normals) EXPECT_NEAR(n.z, 1, 1e-6);
    EXPECT_NEAR(length(points[4] - square[2]), 0, 1e-6);
}

// Sec. 15.5: ReadAsciiObj with &uvs as the last argument.
TEST(BookCh15, ReadAsciiObjWithUvs) {
    string filename = SquareObjFile();
    vector<vec3> points;
    vector<vec3> normals;
    vector<int3> triangles;
    vector<vec2> uvs;  // vertex texture coordinates
    ASSERT_TRUE(ReadAsciiObj(filename, points, triangles, &normals, &uvs));
    EXPECT_EQ(points.size(), 4u);
    EXPECT_EQ(triangles.size(), 2u);
    ASSERT_EQ(uvs.size(), points.size());
    for (size_t i = 0; i < points.size(); i++) {
        EXPECT_FLOAT_EQ(uvs[i].x, .5f * (points[i].x + 1)) << "uv " << i << " read with its point";
        EXPECT_FLOAT_EQ(normals[i].z, 1);
    }
    // "the number of bytes is points.size()*sizeof(vec3); the address is given by points.data()"
    EXPECT_EQ(points.size() * sizeof(vec3), 4 * 3 * sizeof(float));
}

// Sec. 15.6: the u and v axes of each vertex, from each triangle's M = P*Invert(T).
TEST(BookCh15, SetAxes) {
    vector<vec3> points = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    vector<vec2> uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    vector<int3> triangles = {{0, 1, 2}, {0, 2, 3}};
    vector<vec3> us, vs;  // u axis and v axis for each vertex
    auto SetAxes = [&]() {
        us.resize(points.size());
        vs.resize(points.size());
        for (size_t i = 0; i < triangles.size(); i++) {
            int3 t = triangles[i];
            vec3 p1 = points[t.i1], p2 = points[t.i2], p3 = points[t.i3];
            vec2 t1 = uvs[t.i1], t2 = uvs[t.i2], t3 = uvs[t.i3];
            // from sec. 4.2:
            mat3 P = Transpose(mat3(p1, p2, p3));
            mat3 T = Transpose(mat3(vec3(t1, 1), vec3(t2, 1), vec3(t3, 1)));
            mat3 M = P * Invert(T);
            vec3 uAxis = normalize(M * vec3(1, 0, 0));
            vec3 vAxis = normalize(M * vec3(0, 1, 0));
            // accumulate triangle u,v axes at each vertex
            us[t.i1] += uAxis;
            us[t.i2] += uAxis;
            us[t.i3] += uAxis;
            vs[t.i1] += vAxis;
            vs[t.i2] += vAxis;
            vs[t.i3] += vAxis;
        }
        // unitize the axes
        for (size_t i = 0; i < points.size(); i++) {
            us[i] = normalize(us[i]);
            vs[i] = normalize(vs[i]);
        }
    };
    SetAxes();
    for (size_t i = 0; i < points.size(); i++) {
        EXPECT_NEAR(dot(us[i], vec3(1, 0, 0)), 1, 1e-5) << "u runs along x at vertex " << i;
        EXPECT_NEAR(dot(vs[i], vec3(0, 1, 0)), 1, 1e-5) << "v runs along y at vertex " << i;
    }
}

// Sec. 15.6: texture and bump maps from files, and a bump map computed from depth pixels.
TEST(BookCh15, TextureAndBumpMaps) {
    BOOK_CANVAS(canvas, 16, 16);
    // A depth file of 3 channels (the book's GetNormals reads 3 bytes a pixel): flat in its lower half,
    // rising toward its top edge in the upper half (the file's rows run top down).
    string depthFile = bookcanvas::TempPath("ch15_depth.png");
    vector<unsigned char> rgb(20 * 10 * 3);
    for (int j = 0; j < 10; j++)
        for (int i = 0; i < 20; i++)
            for (int k = 0; k < 3; k++) rgb[(j * 20 + i) * 3 + k] = (unsigned char)(j < 5 ? (5 - j) * 40 : 0);
    ASSERT_TRUE(stbi_write_png(depthFile.c_str(), 20, 10, 3, rgb.data(), 20 * 3));
    string textureFile = bookcanvas::TempPath("ch15_texture.png");
    ASSERT_TRUE(abinitio::WritePNG(textureFile, abinitio::Image(8, 8)));
    const char *textureFilename = textureFile.c_str(), *normalFilename = textureFilename;
    const char *filename = depthFile.c_str();

    GLuint textureName = 0, normalName = 0;
    int textureUnit = 0, normalUnit = 1;
    // read texture and bump images from file, store in GPU
    textureName = LoadTexture(textureFilename, textureUnit);
    normalName = LoadTexture(normalFilename, normalUnit);
    EXPECT_NE(textureName, 0u);
    EXPECT_NE(normalName, 0u);
    EXPECT_NE(textureName, normalName);
    glDeleteTextures(1, &normalName);

    int w, h, nChan;
    unsigned char *depthPixels = stbi_load(filename, &w, &h, &nChan, 0);
    ASSERT_NE(depthPixels, nullptr);
    EXPECT_EQ(nChan, 3);
    unsigned char *normalPixels = GetNormals(depthPixels, w, h);
    ASSERT_NE(normalPixels, nullptr);
    normalName = LoadTexture(normalPixels, normalUnit);
    ASSERT_NE(normalName, 0u);
    // The upper half rises toward the top: its normals lean down (green below 127), none sideways; the
    // lower half is flat. The normal map lies the same way up as the depth file read by LoadTexture.
    GLuint depthName = LoadTexture(filename, 2);
    ASSERT_NE(depthName, 0u);
    auto texels = [](GLuint name, int unit) {
        vector<unsigned char> t(20 * 10 * 4);
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, name);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
        return t;  // rows bottom up, as textures are
    };
    vector<unsigned char> depthTex = texels(depthName, 2), normalTex = texels(normalName, normalUnit);
    int upper = 4 * (8 * 20 + 10), lower = 4 * (1 * 20 + 10);  // texels (10, 8) and (10, 1)
    EXPECT_GT(depthTex[upper], 0) << "the depth file's top is at the texture's top";
    EXPECT_EQ(depthTex[lower], 0);
    EXPECT_LT(normalTex[upper + 1], 110) << "sloped normals there too";
    EXPECT_NEAR(normalTex[upper + 0], 127, 1);
    EXPECT_NEAR(normalTex[lower + 1], 127, 1) << "flat at the bottom";
    EXPECT_EQ(normalTex[lower + 2], 255);
    GLint texW = 0;
    glActiveTexture(GL_TEXTURE0 + normalUnit);
    glBindTexture(GL_TEXTURE_2D, normalName);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &texW);
    EXPECT_EQ(texW, w);
    glDeleteTextures(1, &depthName);
    delete[] normalPixels;
    stbi_image_free(depthPixels);  // the book writes delete [] depthPixels; stbi_load's memory is malloc'd

    // Changes to Display: the maps on their units, and the u and v axes after points, normals and uvs.
    const char *vShader = R"(
        #version 410 core
        in vec3 point, normal, uaxis, vaxis;
        in vec2 uv;
        out vec3 vUaxis, vVaxis;
        out vec2 vUv;
        void main() { vUv = uv; vUaxis = uaxis + normal; vVaxis = vaxis; gl_Position = vec4(point, 1); }
    )";
    const char *pShader = R"(
        #version 410 core
        in vec3 vUaxis, vVaxis;
        in vec2 vUv;
        uniform sampler2D textureMap, normalMap;
        out vec4 pColor;
        void main() { pColor = vec4(texture(textureMap, vUv).rgb + texture(normalMap, vUv).rgb + vUaxis + vVaxis, 1); }
    )";
    GLuint shaderId = LinkProgramViaCode(&vShader, &pShader), program = shaderId;
    ASSERT_NE(program, 0u);
    glUseProgram(program);
    GLuint vao = 0, vBuffer = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    int nVrts = 3;
    int sizeVrt = 4 * sizeof(vec3) + sizeof(vec2);
    glBufferData(GL_ARRAY_BUFFER, nVrts * sizeVrt, NULL, GL_STATIC_DRAW);
    glActiveTexture(GL_TEXTURE0 + textureUnit);
    glBindTexture(GL_TEXTURE_2D, textureName);
    EXPECT_TRUE(SetUniform(shaderId, "textureMap", textureUnit));
    glActiveTexture(GL_TEXTURE0 + normalUnit);
    glBindTexture(GL_TEXTURE_2D, normalName);
    EXPECT_TRUE(SetUniform(shaderId, "normalMap", normalUnit));
    int nPts = nVrts;
    int sizePts = nPts * sizeof(vec3), sizeTex = nPts * sizeof(vec2);
// The book casts int offsets to void *, as printed here; the warning that draws is silenced.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wint-to-pointer-cast"
    EXPECT_GE(VertexAttribPointer(program, "uaxis", 3, 0, (void *)(2 * sizePts + sizeTex)), 0);
    EXPECT_GE(VertexAttribPointer(program, "vaxis", 3, 0, (void *)(3 * sizePts + sizeTex)), 0);
#pragma GCC diagnostic pop
    void *pointer = nullptr;
    glGetVertexAttribPointerv(glGetAttribLocation(program, "uaxis"), GL_VERTEX_ATTRIB_ARRAY_POINTER,
                              &pointer);
    EXPECT_EQ((size_t)pointer, size_t(2 * sizePts + sizeTex)) << "u axes after points, normals and uvs";
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteBuffers(1, &vBuffer);
    glDeleteVertexArrays(1, &vao);
    glDeleteTextures(1, &normalName);
    glDeleteTextures(1, &textureName);
    DeleteProgram(program);
}

// Sec. 15.7: two of the reader's meshes read by ReadAsciiObj, drawn where their xforms put them; the
// second moved with the library's Mover, which drags a matrix's origin.
TEST(BookCh15, MultipleMeshesClass) {
    BOOK_CANVAS(canvas, 100, 100);
    string file = SquareObjFile();
    vector<char> fullpath(file.begin(), file.end());
    fullpath.push_back(0);
    GLuint program = LinkProgramViaCode(&meshVertex, &meshPixel);
    ASSERT_NE(program, 0u);
    glUseProgram(program);
    GLuint vao = 0, buffers[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buffers);
    Mesh meshes[2];
    for (int i = 0; i < 2; i++) {
        meshes[i].InitBuffer(fullpath.data(), (int)buffers[i]);
        meshes[i].program = program;
        meshes[i].view = Scale(.5f);  // the screen spans -2..2
    }
    EXPECT_EQ(meshes[0].filename, file);
    EXPECT_EQ(meshes[1].triangles.size(), 2u);
    meshes[0].xform = Translate(-1, 0, 0) * Scale(.25f);
    meshes[1].xform = Translate(1, 0, 0) * Scale(.25f);
    // Drag the second mesh's origin up by 25 pixels (a quarter of the screen: 1 unit).
    abinitio::Mover mover;
    mat4 modelview = Scale(.5f), persp;
    mover.Down(&meshes[1].xform, 75, 50, modelview, persp, 100, 100);
    mover.Drag(75, 75, modelview, persp, 100, 100);
    mover.Up();
    EXPECT_NEAR(MatrixOrigin(meshes[1].xform).y, 1, 1e-3);
    for (Mesh &m : meshes) m.Draw();
    abinitio::Image image = canvas.Read();
    auto yellow = [](bookcanvas::Rgb p) { return p.r > 200 && p.g > 200 && p.b < 50; };
    EXPECT_GT(bookcanvas::CountNear(image, 25, 50, 3, yellow), 40) << "the first mesh left of centre";
    EXPECT_GT(bookcanvas::CountNear(image, 75, 75, 3, yellow), 40) << "the second, moved up";
    EXPECT_EQ(bookcanvas::CountNear(image, 75, 50, 3, yellow), 0) << "and no longer where it was";
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

}  // namespace
