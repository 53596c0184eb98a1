#include "channel/gl_context.h"

#include <GL/osmesa.h>

#include <cstdint>

namespace cox::channel {

struct GlContext::Impl {
  OSMesaContext ctx{nullptr};
  // OSMesa needs a colour buffer to make a context current; the renderer draws
  // into its own framebuffer object, so a tiny one is enough.
  std::vector<uint8_t> buffer = std::vector<uint8_t>(16 * 16 * 4);
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) {
    throw GlError(
        "OSMesaCreateContextAttribs: no OpenGL 4.5 core context (is libosmesa6 installed, "
        "and is GALLIUM_DRIVER unset or llvmpipe?)");
  }
  MakeCurrent();
}

GlContext::~GlContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void GlContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    throw GlError("OSMesaMakeCurrent failed");
  }
}

std::string GlContext::Version() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s ? s : "?";
}

std::string GlContext::RendererName() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "?";
}

void* GlContext::GetProc(const char* name) const {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace cox::channel
