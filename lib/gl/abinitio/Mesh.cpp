// Mesh.cpp: reading, buffering and drawing a Mesh (see Mesh.h).
#include "abinitio/Mesh.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/Texture.h"

namespace abinitio {

namespace {

// Fixed attribute locations (as the book's mesh shader has them): 0 point, 1 normal, 2 uv.
// The normal goes through the normal matrix, not the modelview (whose upper 3x3 skews normals under
// non-uniform scale). The lit varyings are centroid: under multisampling a pixel only partly covered
// is shaded from a point inside the triangle, so no normal extrapolated past a silhouette lights it.
// What is differentiated is not centroid (centroid samples are not a pixel apart, so their
// differences are not derivatives): the uv, which texture filtering differentiates, and a plain copy
// of the position for the faceted normal.
const char *meshVertexShader = R"(
    #version 410 core
    layout(location = 0) in vec3 point;
    layout(location = 1) in vec3 normal;
    layout(location = 2) in vec2 uv;
    centroid out vec3 vPoint, vNormal, vObject;
    out vec2 vUv;
    out vec3 vFacetPoint;
    uniform mat4 modelview, persp;
    uniform mat3 normalMatrix;
    void main() {
        vObject = point;
        vPoint = vFacetPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = normalMatrix * normal;
        vUv = uv;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";

// Phong lighting in eye space (eye at the origin), the part of the mesh and soup pixel shaders both
// have. Faceted: the cross product of the screen-space derivatives of the position is the plane's
// normal, constant over each triangle (sec 15.3); it always faces the viewer (screen x cross screen
// y), so one-sided lighting flips it on back faces.
const char *lighting = R"(
    out vec4 pColor;
    uniform vec3 light, color;
    uniform float amb, dif, spc, shininess;
    uniform bool twoSided;
    vec3 FacetNormal(vec3 p) {
        vec3 N = normalize(cross(dFdx(p), dFdy(p)));   // faces the viewer on every triangle
        return !twoSided && !gl_FrontFacing ? -N : N;  // one-sided: a back face points away
    }
    vec4 Lit(vec3 N, vec3 p, vec3 base) {
        vec3 L = normalize(light - p);
        vec3 E = normalize(-p);  // point to eye
        vec3 R = reflect(-L, N);
        float d = max(0, dot(N, L));
        float s = d > 0 ? pow(max(0, dot(R, E)), shininess) : 0;
        return vec4(clamp(base * (amb + dif * d) + spc * s * vec3(1), 0, 1), 1);
    }
)";

const char *meshPixelMain = R"(
    centroid in vec3 vPoint, vNormal, vObject;
    in vec2 vUv;
    in vec3 vFacetPoint;
    uniform bool faceted, useTexture, useCleaver;
    uniform vec4 cleaver;
    uniform sampler2D textureImage;
    void main() {
        if (useCleaver && dot(cleaver, vec4(vObject, 1)) > 0) discard;
        vec3 N;
        if (faceted) {
            N = FacetNormal(vFacetPoint);
        } else {
            N = normalize(vNormal);                    // interpolated normals are not unit length
            if (twoSided && !gl_FrontFacing) N = -N;   // two-sided: light the back as if it faced us
        }
        pColor = Lit(N, vPoint, useTexture ? texture(textureImage, vUv).rgb : color);
    }
)";

// A triangle soup's shaders (SetTriangleSoup): the faceted branch of the mesh shader alone, with the one
// varying it needs. A million-triangle STL spends its time setting up triangles, and each varying is
// more per-triangle setup on a software rasteriser; the picture is the mesh shader's, faceted.
const char *soupVertexShader = R"(
    #version 410 core
    layout(location = 0) in vec3 point;
    out vec3 vPoint;
    uniform mat4 modelview, persp;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";
const char *soupPixelMain = R"(
    in vec3 vPoint;
    void main() { pColor = Lit(FacetNormal(vPoint), vPoint, color); }
)";

// Links a vertex shader with the pixel shader made of the shared lighting and main.
GLuint LinkLit(const char *vertexShader, const char *pixelMain) {
    std::string pixel = std::string("#version 410 core\n") + lighting + pixelMain;
    const char *pixelShader = pixel.c_str();
    return LinkProgramViaCode(&vertexShader, &pixelShader);
}

// Uses the program and sets the uniforms the mesh and soup shaders share: transforms and lighting.
void UseLit(GLuint program, const MeshStyle &style, const mat4 &modelview, const mat4 &persp) {
    glUseProgram(program);
    SetUniform(program, "modelview", modelview);
    SetUniform(program, "persp", persp);
    SetUniform(program, "light", style.light);
    SetUniform(program, "color", style.color);
    SetUniform(program, "amb", style.ambient);
    SetUniform(program, "dif", style.diffuse);
    SetUniform(program, "spc", style.specular);
    SetUniform(program, "shininess", style.shininess);
    SetUniform(program, "twoSided", style.twoSided);
}

// Draws with the vertex array bound and back faces culled if asked (counter-clockwise front faces,
// sec 15.4), then unbinds it and puts GL_CULL_FACE back as it was.
template <class DrawCall>
void DrawCulled(const VertexArray &vao, bool cullBackFaces, DrawCall draw) {
    GLboolean wasCulling = glIsEnabled(GL_CULL_FACE);
    if (cullBackFaces) {
        glFrontFace(GL_CCW);     // front faces are counter-clockwise
        glEnable(GL_CULL_FACE);  // do not rasterize back faces
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    vao.Bind();
    draw();
    glBindVertexArray(0);
    if (wasCulling)
        glEnable(GL_CULL_FACE);
    else
        glDisable(GL_CULL_FACE);
}

void Report(const std::string &message, std::string *error) {
    if (error)
        *error = message;
    else
        std::fprintf(stderr, "%s\n", message.c_str());
}

}  // namespace

// Deletes the GL objects (their handles do it) and leaves the hierarchy tidy.
Mesh::~Mesh() { Unlink(); }

Mesh::Mesh(Mesh &&other) noexcept { Take(other); }

Mesh &Mesh::operator=(Mesh &&other) noexcept {
    if (this != &other) {
        Unlink();
        Take(other);
    }
    return *this;
}

// Moves everything from other; children and parent then refer to this instead of other.
void Mesh::Take(Mesh &other) noexcept {
    points = std::move(other.points);
    normals = std::move(other.normals);
    uvs = std::move(other.uvs);
    triangles = std::move(other.triangles);
    file = std::move(other.file);
    textureFile = std::move(other.textureFile);
    toWorld = other.toWorld;
    wrtParent = other.wrtParent;
    style = other.style;
    soup = std::exchange(other.soup, false);
    vao = std::move(other.vao);
    vbo = std::move(other.vbo);
    ebo = std::move(other.ebo);
    texture = std::move(other.texture);
    program = std::move(other.program);
    soupProgram = std::move(other.soupProgram);
    parent = std::exchange(other.parent, nullptr);
    children = std::move(other.children);
    other.children.clear();
    other.points.clear(), other.normals.clear(), other.uvs.clear(), other.triangles.clear();
    for (Mesh *c : children) c->parent = this;
    if (parent) std::replace(parent->children.begin(), parent->children.end(), &other, this);
}

// Detaches this from the hierarchy so no pointer to it survives.
void Mesh::Unlink() noexcept {
    if (parent) {
        auto &siblings = parent->children;
        siblings.erase(std::remove(siblings.begin(), siblings.end(), this), siblings.end());
        parent = nullptr;
    }
    for (Mesh *c : children) c->parent = nullptr;
    children.clear();
}

namespace {

// ReadAsciiObj with normals and uvs; where only those are broken (faces citing normals or uvs the file
// lacks, as tinyobjloader's catmark_torus_creases0.obj cites 128 normals and has none), the file is read
// again without them, with a warning that names the problem: the shape is intact and the normals are
// computed from the faces, as for a file that has none. Other errors fail as ReadAsciiObj's do.
bool ReadObjForDisplay(const std::string &filename, MeshData &m, std::string &error) {
    if (ReadAsciiObj(filename, m, &error)) return true;
    std::string first = error, ignored;
    const char *without[] = {"normals", "normals and texture coordinates"};
    for (int attempt = 0; attempt < 2; attempt++) {
        m = MeshData();
        std::vector<vec2> *uvs = attempt == 0 ? &m.uvs : nullptr;
        if (!ReadAsciiObj(filename, m.points, m.triangles, nullptr, uvs, &ignored)) continue;
        std::fprintf(stderr, "warning: %s; read without its %s (the normals computed from the faces)\n",
                     first.c_str(), without[attempt]);
        return true;
    }
    error = first;
    return false;
}

}  // namespace

bool ReadMeshFile(const std::string &filename, MeshData &data, const MeshReadOptions &options,
                  std::string *error) {
    std::string why, ext = FileExtension(filename);
    MeshData m;
    if (ext == ".obj") {
        if (!ReadObjForDisplay(filename, m, why)) return Report(why, error), false;
    } else if (ext == ".stl" && options.weldStl) {
        if (!ReadSTL(filename, m.points, m.triangles, &why)) return Report(why, error), false;
    } else if (ext == ".stl" && options.stlPointsOnly) {
        if (!ReadSTLPoints(filename, m.points, &why)) return Report(why, error), false;
        if (m.points.empty()) return Report(filename + ": no triangles", error), false;
        if (options.standardize) SetUnitSize(m.points);
        data = std::move(m);
        if (error) error->clear();
        return true;
    } else if (ext == ".stl") {
        // three points per facet, each with the facet's normal: triangle i is points 3i, 3i+1, 3i+2
        if (!ReadSTL(filename, m.points, m.normals, &why)) return Report(why, error), false;
        m.triangles.resize(m.points.size() / 3);
        for (size_t i = 0; i < m.triangles.size(); i++)
            m.triangles[i] = int3(int(3 * i), int(3 * i + 1), int(3 * i + 2));
    } else {
        return Report(filename + ": not a mesh file (expected .obj or .stl)", error), false;
    }
    bool cloud = options.pointCloud && ext == ".obj" && !m.points.empty();
    if (m.triangles.empty() && !cloud) return Report(filename + ": no triangles", error), false;
    if (options.standardize) SetUnitSize(m.points);
    if (m.triangles.empty()) m.normals.clear(), m.uvs.clear();  // a point cloud: its points alone
    // the reader splits a point wherever its uv differs (a texture seam): smooth across it, or the
    // seam shades as a crease and cracks open when displaced along the normals
    if (!m.triangles.empty() && m.normals.size() != m.points.size())
        SetVertexNormalsByPosition(m.points, m.triangles, m.normals);
    data = std::move(m);
    if (error) error->clear();
    return true;
}

// Reads into temporaries first, so a failure leaves the mesh as it was.
bool Mesh::Read(const std::string &filename, std::string *error, bool standardize) {
    MeshData data;
    if (!ReadMeshFile(filename, data, {.standardize = standardize}, error)) return false;
    if (!Set(std::move(data))) return Report(filename + ": bad triangle index", error), false;
    // an STL model's facets are its shape (sec 15.1)
    if (FileExtension(filename) == ".stl") style.faceted = true;
    file = filename;
    return true;
}

bool Mesh::ReadTexture(const std::string &filename, std::string *error) {
    Texture t;
    std::string why;
    if (!abinitio::ReadTexture(filename, t, 0, true, &why)) return Report(why, error), false;
    texture = std::move(t);
    textureFile = filename;
    if (error) error->clear();
    return true;
}

bool Mesh::Set(const std::vector<vec3> &pts, const std::vector<int3> &tris, const std::vector<vec3> *nrms,
               const std::vector<vec2> *uv) {
    MeshData data{pts, {}, {}, tris};
    if (nrms) data.normals = *nrms;
    if (uv) data.uvs = *uv;
    return Set(std::move(data));
}

bool Mesh::Set(MeshData &&data) {
    int n = int(data.points.size());
    for (const int3 &t : data.triangles)
        if (t.i1 < 0 || t.i2 < 0 || t.i3 < 0 || t.i1 >= n || t.i2 >= n || t.i3 >= n) return Clear(), false;
    points = std::move(data.points);
    triangles = std::move(data.triangles);
    normals = std::move(data.normals);
    uvs = std::move(data.uvs);
    soup = false;
    if (normals.size() != points.size()) SetVertexNormals(points, triangles, normals);
    if (uvs.size() != points.size()) uvs.clear();
    file.clear();
    Buffer();
    return true;
}

bool Mesh::SetTriangleSoup(std::vector<vec3> &&pts) {
    if (pts.size() % 3 != 0) return Clear(), false;
    points = std::move(pts);
    normals.clear(), uvs.clear(), triangles.clear();
    soup = true;
    file.clear();
    Buffer();
    return true;
}

std::vector<int3> Mesh::IndexedTriangles() const {
    if (!soup) return triangles;
    std::vector<int3> t(points.size() / 3);
    for (size_t i = 0; i < t.size(); i++) t[i] = int3(int(3 * i), int(3 * i + 1), int(3 * i + 2));
    return t;
}

void Mesh::Clear() {
    points.clear(), normals.clear(), uvs.clear(), triangles.clear();
    soup = false;
    file.clear();
    vao.Reset();
    vbo.Reset();
    ebo.Reset();
}

// One VBO: points, then normals, then uvs (sec 15.5 "Modify the application"), and an EBO of triangles.
void Mesh::Buffer() {
    if (TriangleCount() == 0) {
        vao.Reset(), vbo.Reset(), ebo.Reset();
        return;
    }
    if (soup) {  // the points alone: the faceted normal comes from their derivatives, no index is needed
        vao.Create();
        ebo.Reset();
        vbo.Create(GL_ARRAY_BUFFER, points.data(), points.size() * sizeof(vec3));
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        glDisableVertexAttribArray(1);
        glVertexAttrib3f(1, 0, 0, 1);
        glDisableVertexAttribArray(2);
        glVertexAttrib2f(2, 0, 0);
        glBindVertexArray(0);
        return;
    }
    size_t sPts = points.size() * sizeof(vec3), sNrm = normals.size() * sizeof(vec3),
           sUvs = uvs.size() * sizeof(vec2);
    vao.Create();  // replaces (deletes) any previous VAO, so re-buffering leaks nothing
    vbo.Create(GL_ARRAY_BUFFER, nullptr, sPts + sNrm + sUvs);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sPts), points.data());
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sPts), GLsizeiptr(sNrm), normals.data());
    if (sUvs) glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sPts + sNrm), GLsizeiptr(sUvs), uvs.data());
    ebo.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void *>(sPts));
    if (sUvs) {
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void *>(sPts + sNrm));
    } else {
        glDisableVertexAttribArray(2);
        glVertexAttrib2f(2, 0, 0);
    }
    glBindVertexArray(0);
}

void Mesh::Display(const Camera &camera) const {
    // camera.modelview is the world-to-eye view; Display(view, persp) appends toWorld
    Display(camera.modelview, camera.persp);
}

void Mesh::Display(const mat4 &view, const mat4 &persp) const {
    if (TriangleCount() == 0 || !vao) return;
    if (soup && !style.useCleaver) return DisplaySoup(view * toWorld, persp);
    if (!program) {
        program.Reset(LinkLit(meshVertexShader, meshPixelMain));
        if (!program) return;
    }
    mat4 modelview = view * toWorld;
    bool textured = style.useTexture && texture && !uvs.empty();
    UseLit(program, style, modelview, persp);
    SetUniform(program, "normalMatrix", NormalMatrix(modelview));
    SetUniform(program, "faceted", style.faceted || soup);  // a soup has no normals to smooth with
    SetUniform(program, "useTexture", textured);
    SetUniform(program, "useCleaver", style.useCleaver);
    SetUniform(program, "cleaver", style.cleaver);
    SetUniform(program, "textureImage", 0);
    if (textured) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
    }
    DrawCulled(vao, style.cullBackFaces, [&] {
        if (soup)
            glDrawArrays(GL_TRIANGLES, 0, GLsizei(points.size()));
        else
            glDrawElements(GL_TRIANGLES, GLsizei(3 * triangles.size()), GL_UNSIGNED_INT, nullptr);
    });
}

void Mesh::DisplaySoup(const mat4 &modelview, const mat4 &persp) const {
    if (!soupProgram) {
        soupProgram.Reset(LinkLit(soupVertexShader, soupPixelMain));
        if (!soupProgram) return;
    }
    UseLit(soupProgram, style, modelview, persp);
    DrawCulled(vao, style.cullBackFaces, [&] { glDrawArrays(GL_TRIANGLES, 0, GLsizei(points.size())); });
}

void Mesh::AddChild(Mesh *child) {
    if (!child || child == this) return;
    if (child->parent) {
        auto &siblings = child->parent->children;
        siblings.erase(std::remove(siblings.begin(), siblings.end(), child), siblings.end());
    }
    child->parent = this;
    children.push_back(child);
}

void Mesh::SetToWorld(const mat4 &m) {
    toWorld = m;
    UpdateToWorld();
}

void Mesh::UpdateToWorld() {
    for (Mesh *c : children) {
        c->toWorld = toWorld * c->wrtParent;
        c->UpdateToWorld();
    }
}

int Mesh::Euler() const {
    std::vector<int> remap;
    int n = WeldPoints(points, remap);
    return EulerCharacteristic(n, RemapTriangles(IndexedTriangles(), remap));
}

int Mesh::Genus() const {
    std::vector<int> remap;
    int n = WeldPoints(points, remap);
    return abinitio::Genus(n, RemapTriangles(IndexedTriangles(), remap));
}

}  // namespace abinitio
