// OSMesa back end: Mesa's off-screen interface, always on the CPU (llvmpipe).
// libOSMesa is opened at run time so that the program starts on machines
// without it and never links libGL (which would turn every call into a no-op).

#include <dlfcn.h>

#include <GL/osmesa.h>

#include <array>
#include <stdexcept>
#include <string>

#include "backends.h"

namespace liondance::detail {

namespace {

using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
using DestroyContext = void (*)(OSMesaContext);
using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcAddress = OSMESAproc (*)(const char*);

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    library_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!library_) library_ = dlopen("libOSMesa.so.6", RTLD_NOW | RTLD_LOCAL);
    if (!library_) throw std::runtime_error(std::string("dlopen libOSMesa.so.8: ") + dlerror());
    create_ = reinterpret_cast<CreateContextAttribs>(symbol("OSMesaCreateContextAttribs"));
    destroy_ = reinterpret_cast<DestroyContext>(symbol("OSMesaDestroyContext"));
    make_current_ = reinterpret_cast<MakeCurrent>(symbol("OSMesaMakeCurrent"));
    get_proc_ = reinterpret_cast<GetProcAddress>(symbol("OSMesaGetProcAddress"));
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = create_(attributes, nullptr);
    if (!context_) {
      dlclose(library_);
      throw std::runtime_error("OSMesaCreateContextAttribs (3.3 core) returned NULL");
    }
    makeCurrent();
    loadGl();
  }

  ~OsmesaContext() override {
    forgetGl(*this);
    make_current_(nullptr, nullptr, 0, 0, 0);  // releases the buffer's framebuffer
    destroy_(context_);
    // libOSMesa stays loaded: llvmpipe's threads and LLVM's globals do not
    // survive being unloaded.
  }

  void makeCurrent() override {
    // OSMesa wants a colour buffer bound even though frames go to an FBO.
    if (!make_current_(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide))
      throw std::runtime_error("OSMesaMakeCurrent failed");
    loadGlFor(*this);
  }

  std::string name() const override { return "osmesa"; }

  Proc procAddress(const char* name) const override { return reinterpret_cast<Proc>(get_proc_(name)); }

 private:
  void* symbol(const char* name) {
    void* s = dlsym(library_, name);
    if (!s) {
      std::string why = std::string("libOSMesa lacks ") + name;
      dlclose(library_);
      throw std::runtime_error(why);
    }
    return s;
  }

  static constexpr int kBufferSide = 4;
  void* library_ = nullptr;
  CreateContextAttribs create_ = nullptr;
  DestroyContext destroy_ = nullptr;
  MakeCurrent make_current_ = nullptr;
  GetProcAddress get_proc_ = nullptr;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4 * kBufferSide * kBufferSide> buffer_{};
};

}  // namespace

std::unique_ptr<GlContext> createOsmesaContext() { return std::make_unique<OsmesaContext>(); }

}  // namespace liondance::detail
