// Mesh.h: a triangle mesh read from an OBJ or STL file and drawn with its own GPU buffers (book ch. 15,
// secs 15.1-15.5; the Mesh class of the book's library, used again in chs. 19, 20 and 22).
// A Mesh owns one VAO, one VBO (all points, then all normals, then all uvs, as the book lays it out)
// and one EBO of triangles; it is move-only, so a copy can never delete those objects twice. A triangle
// soup (SetTriangleSoup: an unwelded STL, every three points a triangle) has its points alone, no EBO,
// and is drawn with glDrawArrays by a faceted-only shader.
// Drawing uses the mesh shader: Phong lighting in eye space with normals transformed by the normal
// matrix (the inverse transpose, correct under non-uniform scale), optionally faceted from dFdx/dFdy
// (sec 15.3, no duplicated vertices), two-sided, textured through uvs, cleaved by a plane, and with
// back faces culled (sec 15.4).
// GL objects belong to the context current when Read/Set/Buffer ran; call Display with it current.
#pragma once
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/GLObjects.h"
#include "abinitio/MeshIO.h"
#include "abinitio/VecMat.h"

namespace abinitio {

// How a mesh file is read (ReadMeshFile, Mesh::Read).
struct MeshReadOptions {
    bool standardize = true;  // fit the points into +/-1 (sec 10.2)
    // STL only: weld bit-identical points into one, so the mesh is indexed and closed (sec 15.1). Off,
    // each facet keeps its own three points and the file's facet normal: the same picture (an STL is
    // drawn faceted), read without the cost of welding, for a viewer that only displays it.
    bool weldStl = true;
    // STL only, with weldStl off: the points alone, three a facet (triangle i is points 3i, 3i+1, 3i+2),
    // and neither normals nor triangles, for Mesh::SetTriangleSoup (drawn faceted, the same picture).
    bool stlPointsOnly = false;
    // OBJ only: a file without faces (a point cloud) gives its points, instead of failing "no triangles".
    bool pointCloud = false;
};

// Reads an .obj or .stl file into plain arrays as Mesh::Read does (normals computed when the file has
// none; an OBJ whose faces cite normals or uvs it lacks is read without them, with a warning on
// stderr), without GL, so a caller can read before it has a context. False with *error naming the file.
bool ReadMeshFile(const std::string &filename, MeshData &data, const MeshReadOptions &options = {},
                  std::string *error = nullptr);

// How a Mesh is shaded; every field is a uniform of the mesh shader or a GL state set around the draw.
struct MeshStyle {
    vec3 color = vec3(1, 1, 1);   // surface colour (ignored where the texture is used)
    vec3 light = vec3(-1, 2, 2);  // local light position, EYE space (fixed to the viewer)
    float ambient = .15f, diffuse = .8f, specular = .4f, shininess = 50;
    bool faceted = false;             // normal from dFdx/dFdy of the eye-space position (sec 15.3)
    bool twoSided = true;             // light back faces with the reversed normal
    bool cullBackFaces = false;       // glEnable(GL_CULL_FACE) with counter-clockwise front faces (sec 15.4)
    bool useTexture = true;           // use the texture if one is loaded and the mesh has uvs
    bool useCleaver = false;          // discard the part of the mesh where dot(cleaver, (p, 1)) > 0
    vec4 cleaver = vec4(0, 0, 1, 0);  // plane in OBJECT space (after standardising)
};

class Mesh {
public:
    // CPU copy of the mesh, as buffered (OBJ vertices are distinct v/vt/vn triplets; STL points welded).
    std::vector<vec3> points, normals;
    std::vector<vec2> uvs;  // empty when the file had none
    std::vector<int3> triangles;
    std::string file;  // the file last read successfully ("" if built with Set)
    std::string textureFile;

    mat4 toWorld;    // object to world: the modelview used is camera.modelview * toWorld
    mat4 wrtParent;  // this mesh's frame relative to its parent's (articulation, ch. 22)
    Mesh *parent = nullptr;
    std::vector<Mesh *> children;  // not owned
    MeshStyle style;

    Mesh() = default;
    ~Mesh();
    Mesh(const Mesh &) = delete;
    Mesh &operator=(const Mesh &) = delete;
    // Moves the GL objects and the hierarchy links (children and parent are re-pointed at the new object).
    Mesh(Mesh &&other) noexcept;
    Mesh &operator=(Mesh &&other) noexcept;

    // Reads an .obj (points, triangles, normals and uvs if present) or .stl (ASCII or binary; identical
    // points welded, so it is indexed and drawn faceted via dFdx/dFdy, sec 15.1) file, computes vertex
    // normals if the file has none (averaged per position, so a texture seam stays smooth), fits it
    // into +/-1 if standardize (sec 10.2), and buffers it.
    // On failure returns false with *error (or stderr when null) naming the file, and the mesh is left
    // exactly as it was (a fresh mesh stays empty and Display draws nothing).
    bool Read(const std::string &filename, std::string *error = nullptr, bool standardize = true);
    // Loads a texture image for the uvs (on texture unit 0 when drawn). False with *error if unreadable;
    // the previous texture (if any) is kept.
    bool ReadTexture(const std::string &filename, std::string *error = nullptr);
    // Replaces the geometry (normals computed when empty or the wrong size) and buffers it.
    // False (mesh cleared) if a triangle indexes outside points.
    bool Set(const std::vector<vec3> &points, const std::vector<int3> &triangles,
             const std::vector<vec3> *normals = nullptr, const std::vector<vec2> *uvs = nullptr);
    // Takes the arrays of data without copying them (normals computed when empty or the wrong size)
    // and buffers them. False (mesh cleared) if a triangle indexes outside points.
    bool Set(MeshData &&data);
    // Takes points whose every three are a triangle (an unwelded STL) and buffers them alone: no
    // normals, no index buffer; drawn with glDrawArrays and always faceted. False (mesh cleared) if
    // the count is not a multiple of three.
    bool SetTriangleSoup(std::vector<vec3> &&points);
    // The number of triangles drawn: triangles.size(), or a third of the points of a triangle soup.
    size_t TriangleCount() const { return soup ? points.size() / 3 : triangles.size(); }
    // The triangles as indices: triangles, or (3i, 3i+1, 3i+2) for each of a triangle soup's.
    std::vector<int3> IndexedTriangles() const;
    // Empties the mesh and deletes its GL objects (the texture, transforms and links stay).
    void Clear();
    // (Re)uploads points, normals, uvs and triangles into the mesh's VAO/VBO/EBO.
    void Buffer();

    // Draws with camera.modelview * toWorld and camera.persp. Nothing if the mesh is empty.
    void Display(const Camera &camera) const;
    // Draws with an explicit view (world to eye) and projection: modelview = view * toWorld.
    void Display(const mat4 &view, const mat4 &persp) const;
    // Book-style alias of Display.
    void Draw(const Camera &camera) const { Display(camera); }

    // Appends child and sets its parent to this; UpdateToWorld then places it.
    void AddChild(Mesh *child);
    // Sets toWorld and propagates down the hierarchy: child.toWorld = toWorld * child.wrtParent.
    void SetToWorld(const mat4 &m);
    void UpdateToWorld();

    // Euler characteristic V - E + F and genus of the SURFACE: points split along uv/normal seams are
    // welded first (WeldPoints), so a closed sphere-like model gives 2 and 0. Genus is -1 if the welded
    // mesh is not a closed, consistently oriented manifold.
    int Euler() const;
    int Genus() const;

    bool Empty() const { return TriangleCount() == 0; }
    // The GL objects, for tests and for drawing with another shader (0 when not buffered).
    GLuint Vao() const { return vao.Id(); }
    GLuint Vbo() const { return vbo.Id(); }
    GLuint Ebo() const { return ebo.Id(); }
    GLuint TextureName() const { return texture.Id(); }

private:
    VertexArray vao;
    abinitio::Buffer vbo, ebo;
    Texture texture;
    mutable Program program;      // the mesh shader, built on first Display
    mutable Program soupProgram;  // the faceted-only shader of a triangle soup, built on its first Display
    bool soup = false;            // points alone, three a triangle (SetTriangleSoup); triangles is empty
    // Draws a triangle soup (no cleaver) with its own faceted shader.
    void DisplaySoup(const mat4 &modelview, const mat4 &persp) const;
    // Takes other's contents, fixing the hierarchy links to point at this.
    void Take(Mesh &other) noexcept;
    // Removes this from its parent's children and clears children's parent pointers.
    void Unlink() noexcept;
};

}  // namespace abinitio
