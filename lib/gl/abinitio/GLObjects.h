// GLObjects.h: owning handles for GL objects. Move-only, so a copy can never delete twice;
// each converts to its GLuint so it passes straight to GL and to the book's functions.
#pragma once
#include "abinitio/GLXtras.h"

namespace abinitio {

// Holds one GL name and deletes it with Deleter when destroyed or reassigned.
template <void (*Deleter)(GLuint)>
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
inline void DeleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void DeleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void DeleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void DeleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void DeleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void DeleteProgramObject(GLuint id) { DeleteProgram(id); }
inline void DeleteQuery(GLuint id) { glDeleteQueries(1, &id); }
inline void DeleteSampler(GLuint id) { glDeleteSamplers(1, &id); }
}  // namespace detail

using Program = GLHandle<detail::DeleteProgramObject>;
using Texture = GLHandle<detail::DeleteTexture>;
using Framebuffer = GLHandle<detail::DeleteFramebuffer>;
using Renderbuffer = GLHandle<detail::DeleteRenderbuffer>;
using Query = GLHandle<detail::DeleteQuery>;  // e.g. GL_PRIMITIVES_GENERATED counts
using Sampler = GLHandle<detail::DeleteSampler>;

// A buffer object; Create() makes one, optionally filled with data.
class Buffer : public GLHandle<detail::DeleteBuffer> {
public:
    Buffer() = default;
    // Creates (replacing any previous) a buffer bound to target and fills it with size bytes of data.
    void Create(GLenum target, const void *data, size_t size, GLenum usage = GL_STATIC_DRAW) {
        GLuint id = 0;
        glGenBuffers(1, &id);
        Reset(id);
        glBindBuffer(target, id);
        glBufferData(target, GLsizeiptr(size), data, usage);
    }
};

// A vertex array object; Create() makes and binds one.
class VertexArray : public GLHandle<detail::DeleteVertexArray> {
public:
    void Create() {
        GLuint id = 0;
        glGenVertexArrays(1, &id);
        Reset(id);
        glBindVertexArray(id);
    }
    void Bind() const { glBindVertexArray(*this); }
};

}  // namespace abinitio
