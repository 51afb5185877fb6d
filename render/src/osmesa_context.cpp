#include "osmesa_context.hpp"

#include <GL/gl.h>

#include <stdexcept>

namespace mapfkc::render {

OsmesaContext::OsmesaContext() : surface_(kSurfaceSide * kSurfaceSide * 4) {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesa cannot create an OpenGL context");
  if (!OSMesaMakeCurrent(context_, surface_.data(), GL_UNSIGNED_BYTE, kSurfaceSide, kSurfaceSide)) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa cannot make its OpenGL context current");
  }
}

OsmesaContext::~OsmesaContext() { OSMesaDestroyContext(context_); }

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(context_, surface_.data(), GL_UNSIGNED_BYTE, kSurfaceSide, kSurfaceSide)) {
    throw std::runtime_error("OSMesa cannot make its OpenGL context current");
  }
}

}  // namespace mapfkc::render
