// A linked GLSL program, compiled from vertex and fragment source.
#pragma once

#include <GL/gl.h>

#include <string>

namespace mapfkc::render {

/// Owns a GL program object; the GL context must outlive it. Throws
/// std::logic_error with the compiler's log if the shaders do not build
/// (a programming error: the sources are fixed).
class GlProgram {
 public:
  GlProgram(const std::string& vertex_source, const std::string& fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return program_; }
  GLint uniform(const char* name) const;

 private:
  GLuint program_ = 0;
};

}  // namespace mapfkc::render
