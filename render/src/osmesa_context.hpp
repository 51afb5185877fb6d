// An offscreen OpenGL context drawn by Mesa in software (OSMesa, llvmpipe):
// no display, no window, no GPU needed.
#pragma once

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace mapfkc::render {

/// Creates an RGBA context and makes it current on the calling thread. Its
/// own surface is a small placeholder: the renderer draws into framebuffer
/// objects of the frame's size and reads them back with glReadPixels, which
/// avoids OSMesa's copy of the whole surface on every glFinish. Throws
/// std::runtime_error when OSMesa cannot create a context (an environment
/// fault, not bad input).
class OsmesaContext {
 public:
  OsmesaContext();
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Makes this context current on the calling thread again (cheap).
  void make_current();

 private:
  static constexpr int kSurfaceSide = 16;  // px
  std::vector<std::uint8_t> surface_;
  OSMesaContext context_ = nullptr;
};

}  // namespace mapfkc::render
