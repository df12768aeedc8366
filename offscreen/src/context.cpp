#include "context.h"

#include <glad/gl.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "backends.h"
#include "liondance/base/input_error.h"

namespace liondance {

namespace {

// glad's entry points are process-wide: they belong to the context that loaded
// them last.
std::mutex loaded_mutex;
const GlContext* loaded_for = nullptr;

GLADapiproc loadThrough(void* context, const char* name) {
  return reinterpret_cast<GLADapiproc>(static_cast<const GlContext*>(context)->procAddress(name));
}

std::string glString(GLenum which) {
  const GLubyte* s = glGetString(which);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

const std::array<EnumName<Backend>, 3> kBackendNames{
    {{Backend::kAuto, "auto"}, {Backend::kOsmesa, "osmesa"}, {Backend::kEgl, "egl"}}};

const char* toString(Backend backend) { return nameOf(kBackendNames, backend); }

Backend parseBackend(const std::string& text, const std::string& option) {
  return parseName(kBackendNames, text, "", option);
}

void GlContext::loadGl() {
  detail::loadGlFor(*this);
  renderer_ = glString(GL_RENDERER);
  version_ = glString(GL_VERSION);
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 3 || (major == 3 && minor < 3))
    throw std::runtime_error(name() + ": OpenGL 3.3 core is needed, got " + version_);
}

namespace detail {

void loadGlFor(const GlContext& context) {
  std::lock_guard<std::mutex> lock(loaded_mutex);
  if (loaded_for == &context) return;
  if (gladLoadGLUserPtr(&loadThrough, const_cast<GlContext*>(&context)) == 0)
    throw std::runtime_error(context.name() + ": cannot load the OpenGL entry points");
  loaded_for = &context;
}

void forgetGl(const GlContext& context) {
  std::lock_guard<std::mutex> lock(loaded_mutex);
  if (loaded_for == &context) loaded_for = nullptr;
}

}  // namespace detail

namespace {

/// The device index from the environment, or -1.
int deviceFromEnvironment() {
  const char* text = std::getenv("LIONDANCE_EGL_DEVICE");
  if (!text || !*text) return -1;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 1'000'000)
    throw InputError::option("LIONDANCE_EGL_DEVICE",
                             "must be a device index (0, 1, ...), not \"" + std::string(text) + "\"");
  return static_cast<int>(value);
}

/// The first hardware EGL device, or -1.
int firstHardwareDevice() {
  for (const EglDeviceInfo& device : listEglDevices())
    if (!device.software) return device.index;
  return -1;
}

}  // namespace

std::unique_ptr<GlContext> createContext(const ContextRequest& request, std::string* log) {
  std::string attempts;
  auto attempt = [&](const char* what, auto&& create) -> std::unique_ptr<GlContext> {
    try {
      return create();
    } catch (const std::runtime_error& e) {
      attempts += std::string(attempts.empty() ? "" : "; ") + what + ": " + e.what();
      if (log) *log += std::string(what) + " failed: " + e.what() + "\n";
      return nullptr;
    }
  };
  const int env_device = deviceFromEnvironment();
  std::unique_ptr<GlContext> context;
  switch (request.backend) {
    case Backend::kOsmesa:
      context = attempt("osmesa", [] { return detail::createOsmesaContext(); });
      break;
    case Backend::kEgl:
    case Backend::kAuto: {
      // An explicit --device must be honoured or fail; the environment's
      // choice and the first hardware device are preferences.
      if (request.device >= 0) {
        context = attempt("egl-device", [&] { return detail::createEglDeviceContext(request.device); });
        break;
      }
      const int device = env_device >= 0 ? env_device : firstHardwareDevice();
      if (device >= 0)
        context = attempt("egl-device", [&] { return detail::createEglDeviceContext(device); });
      else if (log)
        *log += "egl-device skipped: no hardware EGL device\n";
      if (!context)
        context = attempt("egl-surfaceless", [] { return detail::createEglSurfacelessContext(); });
      if (!context && request.backend == Backend::kAuto)
        context = attempt("osmesa", [] { return detail::createOsmesaContext(); });
      break;
    }
  }
  if (!context)
    throw std::runtime_error("no OpenGL back end could start (backend " +
                             std::string(toString(request.backend)) + "): " + attempts);
  return context;
}

}  // namespace liondance
