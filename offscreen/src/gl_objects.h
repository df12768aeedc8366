#pragma once
// GL object names as move-only owners (Magnum's GL/Buffer.h style): each
// type deletes its name when destroyed, so an exception part-way through
// building a renderer or uploading a mesh leaks nothing. Not copyable (two
// owners would delete one name twice); moving hands the name over and leaves
// the source empty (name 0, which is never deleted, so an empty owner needs
// no context). Every owner must be destroyed while its context is current.

#include <glad/gl.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace liondance {

/// Owns one name of the kind `Kind` describes (create / destroy / what).
template <typename Kind>
class GlObject {
 public:
  /// No object yet (name 0).
  GlObject() = default;
  /// A new object; `arguments` go to the create call (a shader's type).
  /// Throws std::runtime_error when GL gives no name.
  template <typename... Arguments>
  static GlObject create(Arguments... arguments) {
    GlObject object(Kind::create(arguments...));
    if (object.name_ == 0) throw std::runtime_error(std::string("cannot create a GL ") + Kind::kWhat);
    return object;
  }

  ~GlObject() { reset(); }
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  /// The GL name, 0 when empty.
  GLuint id() const { return name_; }
  /// Deletes the object now; empty afterwards.
  void reset() noexcept {
    if (name_ != 0) Kind::destroy(name_);
    name_ = 0;
  }

 private:
  explicit GlObject(GLuint name) : name_(name) {}
  GLuint name_ = 0;
};

namespace gl_kind {

struct Buffer {
  static constexpr const char* kWhat = "buffer";
  static GLuint create() {
    GLuint name = 0;
    glGenBuffers(1, &name);
    return name;
  }
  static void destroy(GLuint name) { glDeleteBuffers(1, &name); }
};

struct VertexArray {
  static constexpr const char* kWhat = "vertex array";
  static GLuint create() {
    GLuint name = 0;
    glGenVertexArrays(1, &name);
    return name;
  }
  static void destroy(GLuint name) { glDeleteVertexArrays(1, &name); }
};

struct Framebuffer {
  static constexpr const char* kWhat = "framebuffer";
  static GLuint create() {
    GLuint name = 0;
    glGenFramebuffers(1, &name);
    return name;
  }
  static void destroy(GLuint name) { glDeleteFramebuffers(1, &name); }
};

struct Renderbuffer {
  static constexpr const char* kWhat = "renderbuffer";
  static GLuint create() {
    GLuint name = 0;
    glGenRenderbuffers(1, &name);
    return name;
  }
  static void destroy(GLuint name) { glDeleteRenderbuffers(1, &name); }
};

struct Texture {
  static constexpr const char* kWhat = "texture";
  static GLuint create() {
    GLuint name = 0;
    glGenTextures(1, &name);
    return name;
  }
  static void destroy(GLuint name) { glDeleteTextures(1, &name); }
};

struct Shader {
  static constexpr const char* kWhat = "shader";
  static GLuint create(GLenum type) { return glCreateShader(type); }
  static void destroy(GLuint name) { glDeleteShader(name); }
};

struct Program {
  static constexpr const char* kWhat = "shader program";
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint name) { glDeleteProgram(name); }
};

}  // namespace gl_kind

using GlBuffer = GlObject<gl_kind::Buffer>;
using GlVertexArray = GlObject<gl_kind::VertexArray>;
using GlFramebuffer = GlObject<gl_kind::Framebuffer>;
using GlRenderbuffer = GlObject<gl_kind::Renderbuffer>;
using GlTexture = GlObject<gl_kind::Texture>;
/// GlShader::create(GL_VERTEX_SHADER) etc.
using GlShader = GlObject<gl_kind::Shader>;
using GlProgram = GlObject<gl_kind::Program>;

}  // namespace liondance
