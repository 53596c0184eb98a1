#pragma once
/// An offscreen OpenGL 4.5 core-profile context from OSMesa (llvmpipe here):
/// no display, no window. The context is current on the thread that created
/// it; every GL call of the renderer must run on that thread.
///
/// This header exposes no GL types so it can be included next to either
/// <GL/gl.h> (osmesa.h) or <GL/glcorearb.h> (the renderer).

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cox::channel {

/// Creating the context failed (no OSMesa, no core profile); says why.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  /// Creates a 4.5 core context and makes it current. Throws GlError.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current on the calling thread.
  void MakeCurrent();
  /// "4.5 (Core Profile) Mesa 22.3.6" and "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string Version() const;
  std::string RendererName() const;
  /// Address of a GL function the OSMesa library does not export (nullptr if unknown).
  void* GetProc(const char* name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cox::channel
