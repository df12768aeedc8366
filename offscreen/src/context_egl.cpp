// EGL back end: the device platform (EGL_EXT_device_enumeration +
// EGL_EXT_platform_device) for GPUs, Mesa's surfaceless platform otherwise.
// libEGL is opened at run time; no window system, no surface: frames go to an
// FBO, so the context is made current with EGL_NO_SURFACE.

#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends.h"

namespace liondance {

namespace {

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    case EGL_BAD_DEVICE_EXT:
      return "EGL_BAD_DEVICE_EXT";
    default:
      break;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%04X", static_cast<unsigned>(code));
  return buffer;
}

bool hasExtension(const char* list, const std::string& name) {
  if (!list) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

/// libEGL, opened once per process and never closed (drivers keep threads).
struct EglLibrary {
  void* handle = nullptr;
  std::string open_error;
  PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
  PFNEGLQUERYSTRINGPROC queryString = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  std::string client_extensions;

  EglLibrary() {
    handle = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      open_error = std::string("dlopen libEGL.so.1: ") + dlerror();
      return;
    }
    getProcAddress = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(handle, "eglGetProcAddress"));
    if (!getProcAddress) {
      open_error = "libEGL.so.1 lacks eglGetProcAddress";
      return;
    }
    getError = load<PFNEGLGETERRORPROC>("eglGetError");
    queryString = load<PFNEGLQUERYSTRINGPROC>("eglQueryString");
    initialize = load<PFNEGLINITIALIZEPROC>("eglInitialize");
    bindApi = load<PFNEGLBINDAPIPROC>("eglBindAPI");
    chooseConfig = load<PFNEGLCHOOSECONFIGPROC>("eglChooseConfig");
    createContext = load<PFNEGLCREATECONTEXTPROC>("eglCreateContext");
    destroyContext = load<PFNEGLDESTROYCONTEXTPROC>("eglDestroyContext");
    makeCurrent = load<PFNEGLMAKECURRENTPROC>("eglMakeCurrent");
    getPlatformDisplay = load<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    queryDevices = load<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    queryDeviceString = load<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    if (!getError || !queryString || !initialize || !bindApi || !chooseConfig || !createContext ||
        !destroyContext || !makeCurrent) {
      open_error = "libEGL.so.1 lacks EGL 1.4 core functions";
      return;
    }
    if (const char* s = queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)) client_extensions = s;
  }

  template <typename F>
  F load(const char* name) {
    void* s = dlsym(handle, name);
    if (!s) s = reinterpret_cast<void*>(getProcAddress(name));
    return reinterpret_cast<F>(s);
  }

  void require() const {
    if (!open_error.empty()) throw std::runtime_error(open_error);
  }
  bool clientHas(const std::string& name) const { return hasExtension(client_extensions.c_str(), name); }
  std::string error(const char* call) const {
    return std::string(call) + " failed: " + eglErrorName(getError());
  }
};

EglLibrary& egl() {
  static EglLibrary library;
  return library;
}

std::vector<EGLDeviceEXT> queryDevices(const EglLibrary& lib) {
  if (!lib.clientHas("EGL_EXT_device_enumeration") && !lib.clientHas("EGL_EXT_device_base"))
    throw std::runtime_error("EGL lacks EGL_EXT_device_enumeration");
  if (!lib.queryDevices) throw std::runtime_error("EGL lacks eglQueryDevicesEXT");
  EGLint count = 0;
  if (!lib.queryDevices(0, nullptr, &count)) throw std::runtime_error(lib.error("eglQueryDevicesEXT"));
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (count > 0 && !lib.queryDevices(count, devices.data(), &count))
    throw std::runtime_error(lib.error("eglQueryDevicesEXT"));
  devices.resize(static_cast<std::size_t>(count));
  return devices;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, std::string name) : display_(display), name_(std::move(name)) {
    EglLibrary& lib = egl();
    EGLint major = 0, minor = 0;
    if (!lib.initialize(display_, &major, &minor)) throw std::runtime_error(lib.error("eglInitialize"));
    try {
      const char* extensions = lib.queryString(display_, EGL_EXTENSIONS);
      if (!hasExtension(extensions, "EGL_KHR_surfaceless_context"))
        throw std::runtime_error("display lacks EGL_KHR_surfaceless_context");
      if (!lib.bindApi(EGL_OPENGL_API)) throw std::runtime_error(lib.error("eglBindAPI(EGL_OPENGL_API)"));
      const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                          EGL_PBUFFER_BIT, EGL_NONE};
      EGLConfig config = nullptr;
      EGLint configs = 0;
      if (!lib.chooseConfig(display_, config_attributes, &config, 1, &configs))
        throw std::runtime_error(lib.error("eglChooseConfig"));
      if (configs < 1) {
        // Some surfaceless drivers expose no pbuffer configs; any GL config will do.
        const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        if (!lib.chooseConfig(display_, any, &config, 1, &configs) || configs < 1)
          throw std::runtime_error("eglChooseConfig found no OpenGL config: " + eglErrorName(lib.getError()));
      }
      const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                           3,
                                           EGL_CONTEXT_MINOR_VERSION,
                                           3,
                                           EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                           EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                           EGL_NONE};
      context_ = lib.createContext(display_, config, EGL_NO_CONTEXT, context_attributes);
      if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(lib.error("eglCreateContext (3.3 core)"));
      makeCurrent();
      loadGl();
    } catch (...) {
      if (context_ != EGL_NO_CONTEXT) {
        lib.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        lib.destroyContext(display_, context_);
      }
      throw;
    }
  }

  // The display stays initialised: EGL displays are per process and shared
  // by every context on them (eglTerminate would pull the others' down),
  // Mesa unloads its driver on eglTerminate (leak checkers then lose the
  // driver's frames), and initialising again costs more than keeping it.
  ~EglContext() override {
    EglLibrary& lib = egl();
    forgetGlLoaded();
    lib.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    lib.destroyContext(display_, context_);
  }

  void makeCurrent() override {
    EglLibrary& lib = egl();
    if (!lib.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error(lib.error("eglMakeCurrent (no surface)"));
    detail::loadGlFor(*this);
  }

  std::string name() const override { return name_; }

  Proc procAddress(const char* name) const override {
    return reinterpret_cast<Proc>(egl().getProcAddress(name));
  }

 private:
  void forgetGlLoaded() { detail::forgetGl(*this); }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string name_;
};

}  // namespace

std::vector<EglDeviceInfo> listEglDevices() {
  std::vector<EglDeviceInfo> out;
  EglLibrary& lib = egl();
  if (!lib.open_error.empty()) return out;
  std::vector<EGLDeviceEXT> devices;
  try {
    devices = queryDevices(lib);
  } catch (const std::runtime_error&) {
    return out;
  }
  for (std::size_t i = 0; i < devices.size(); ++i) {
    EglDeviceInfo info;
    info.index = static_cast<int>(i);
    if (lib.queryDeviceString)
      if (const char* s = lib.queryDeviceString(devices[i], EGL_EXTENSIONS)) info.extensions = s;
    info.software = hasExtension(info.extensions.c_str(), "EGL_MESA_device_software");
    out.push_back(std::move(info));
  }
  return out;
}

namespace detail {

std::unique_ptr<GlContext> createEglDeviceContext(int index) {
  EglLibrary& lib = egl();
  lib.require();
  if (!lib.clientHas("EGL_EXT_platform_device") || !lib.getPlatformDisplay)
    throw std::runtime_error("EGL lacks EGL_EXT_platform_device");
  const std::vector<EGLDeviceEXT> devices = queryDevices(lib);
  if (index < 0 || static_cast<std::size_t>(index) >= devices.size())
    throw std::runtime_error("EGL device " + std::to_string(index) + " does not exist (" +
                             std::to_string(devices.size()) + " device(s): 0.." +
                             std::to_string(static_cast<int>(devices.size()) - 1) + ")");
  EGLDisplay display =
      lib.getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(index)], nullptr);
  if (display == EGL_NO_DISPLAY)
    throw std::runtime_error(lib.error("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT)"));
  return std::make_unique<EglContext>(display, "egl-device " + std::to_string(index));
}

std::unique_ptr<GlContext> createEglSurfacelessContext() {
  EglLibrary& lib = egl();
  lib.require();
  if (!lib.clientHas("EGL_MESA_platform_surfaceless") || !lib.getPlatformDisplay)
    throw std::runtime_error("EGL lacks EGL_MESA_platform_surfaceless");
  EGLDisplay display = lib.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY)
    throw std::runtime_error(lib.error("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)"));
  return std::make_unique<EglContext>(display, "egl-surfaceless");
}

}  // namespace detail

}  // namespace liondance
