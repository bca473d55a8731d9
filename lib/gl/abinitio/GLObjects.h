// GLObjects.h: owning handles for GL objects. Move-only, so a copy can never delete twice;
// each converts to its GLuint so it passes straight to GL and to the book's functions, and each
// makes its own object: `Buffer b; b.Create();` rather than glGenBuffers(1, &id) and b.Reset(id).
#pragma once
#include "abinitio/GLXtras.h"

namespace abinitio {

// Holds one GL name, made by Creator and deleted with Deleter when destroyed or reassigned.
template <GLuint (*Creator)(), void (*Deleter)(GLuint)>
class GLHandle {
public:
    GLHandle() = default;
    explicit GLHandle(GLuint id) : id(id) {}
    GLHandle(GLHandle &&other) noexcept : id(other.Release()) {}
    GLHandle &operator=(GLHandle &&other) noexcept {
        if (this != &other) Reset(other.Release());
        return *this;
    }
    GLHandle(const GLHandle &) = delete;
    GLHandle &operator=(const GLHandle &) = delete;
    ~GLHandle() { Reset(); }
    // Only a named handle converts: a temporary's object would be deleted at the end of the statement.
    operator GLuint() const & { return id; }
    operator GLuint() const && = delete;
    GLuint Id() const { return id; }
    explicit operator bool() const { return id != 0; }
    // Deletes the current object (if any) and makes a new one.
    void Create() { Reset(Creator()); }
    // Deletes the current object and takes ownership of newId.
    void Reset(GLuint newId = 0) {
        if (id) Deleter(id);
        id = newId;
    }
    GLuint Release() {
        GLuint r = id;
        id = 0;
        return r;
    }

private:
    GLuint id = 0;
};

namespace detail {
// One new name from a glGen* function, read at the call (the gl* names are loader pointers).
template <class GenNames>
inline GLuint NewName(GenNames gen) {
    GLuint id = 0;
    gen(1, &id);
    return id;
}
// Each handle type's Creator (functions, not lambdas, so that they can be template arguments).
inline GLuint NewBuffer() { return NewName(glGenBuffers); }
inline GLuint NewVertexArray() { return NewName(glGenVertexArrays); }
inline GLuint NewTexture() { return NewName(glGenTextures); }
inline GLuint NewFramebuffer() { return NewName(glGenFramebuffers); }
inline GLuint NewRenderbuffer() { return NewName(glGenRenderbuffers); }
inline GLuint NewQuery() { return NewName(glGenQueries); }
inline GLuint NewSampler() { return NewName(glGenSamplers); }
// An empty program object, to attach shaders to (LinkProgramViaCode makes whole ones).
inline GLuint NewProgram() { return glCreateProgram(); }

inline void DeleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void DeleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void DeleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void DeleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void DeleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void DeleteProgramObject(GLuint id) { DeleteProgram(id); }
inline void DeleteQuery(GLuint id) { glDeleteQueries(1, &id); }
inline void DeleteSampler(GLuint id) { glDeleteSamplers(1, &id); }
}  // namespace detail

using Program = GLHandle<detail::NewProgram, detail::DeleteProgramObject>;
using Texture = GLHandle<detail::NewTexture, detail::DeleteTexture>;
using Framebuffer = GLHandle<detail::NewFramebuffer, detail::DeleteFramebuffer>;
using Renderbuffer = GLHandle<detail::NewRenderbuffer, detail::DeleteRenderbuffer>;
using Query = GLHandle<detail::NewQuery, detail::DeleteQuery>;  // e.g. GL_PRIMITIVES_GENERATED counts
using Sampler = GLHandle<detail::NewSampler, detail::DeleteSampler>;

// A buffer object; Create() makes an empty one, Create(target, data, size) a filled one.
class Buffer : public GLHandle<detail::NewBuffer, detail::DeleteBuffer> {
public:
    using GLHandle::Create;
    // Creates (replacing any previous) a buffer bound to target and fills it with size bytes of data.
    void Create(GLenum target, const void *data, size_t size, GLenum usage = GL_STATIC_DRAW) {
        Create();
        glBindBuffer(target, *this);
        glBufferData(target, GLsizeiptr(size), data, usage);
    }
};

// A vertex array object; Create() makes and binds one.
class VertexArray : public GLHandle<detail::NewVertexArray, detail::DeleteVertexArray> {
public:
    void Create() {
        GLHandle::Create();
        glBindVertexArray(*this);
    }
    void Bind() const { glBindVertexArray(*this); }
};

}  // namespace abinitio
