// The library's context: an OSMesa context around one vgpu device, the caller's colour buffer
// it renders into, and the library-side GL error and strings.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "api.h"

namespace vgpu::gl {

struct Context {
  std::unique_ptr<GLApi> device;
  GLenum format = GL_RGBA;  // OSMESA_RGBA, OSMESA_BGRA, ...
  GLint depthBits = 24, stencilBits = 8, accumBits = 0;

  // The caller's buffer (OSMesaMakeCurrent) and how its pixels are laid out (OSMesaPixelStore).
  void* buffer = nullptr;
  GLenum type = 0;  // GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5
  GLsizei width = 0, height = 0;
  GLint rowLength = 0;
  bool yUp = true;
  bool clampColor = false;
  bool viewportSet = false;  // the first OSMesaMakeCurrent sets the viewport, later ones keep it
  bool floatFramebuffer = false;

  GLenum error = 0;                          // errors the library records itself
  std::map<GLenum, std::string> strings;     // glGetString's results, alive as long as the context
  std::vector<uint32_t> depthCopy;           // OSMesaGetDepthBuffer's copy

  // Copies the device's colour buffer into the caller's buffer in its format (glFlush, glFinish).
  void writeBack();
};

// Makes `c` (null: none) current on the calling thread.
void makeCurrent(Context* c);

}  // namespace vgpu::gl
