#pragma once
// A headless OpenGL 3.3 core context behind one small interface, with one
// class per back end (OSMesa; EGL on a device or surfaceless). The back end's
// library is opened at run time and GL entry points are resolved through it,
// so one binary runs wherever either back end exists. Backend and
// ContextRequest are public (render_choices.h): a render job names them.

#include <memory>
#include <string>
#include <vector>

#include "liondance/offscreen/render_choices.h"

namespace liondance {

class GlContext {
 public:
  using Proc = void (*)();
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current on the calling thread.
  virtual void makeCurrent() = 0;
  /// The back end as chosen: "osmesa", "egl-device 0 (EGL_..._device)", "egl-surfaceless".
  virtual std::string name() const = 0;
  /// Resolves a GL entry point through the back end.
  virtual Proc procAddress(const char* name) const = 0;

  /// GL_RENDERER and GL_VERSION, read once the loader is up.
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }

 protected:
  GlContext() = default;
  /// Loads the GL entry points through procAddress (the context must be
  /// current) and records renderer and version. Throws std::runtime_error.
  void loadGl();

 private:
  std::string renderer_;
  std::string version_;
};

/// Creates and makes current a context. `auto` tries EGL on a hardware
/// device, then EGL surfaceless, then OSMesa, and `log` (when given) receives
/// one line per attempt that failed, with the API's error code. Throws
/// std::runtime_error when no back end can start (message lists every
/// attempt), InputError for a device index that does not exist.
std::unique_ptr<GlContext> createContext(const ContextRequest& request, std::string* log = nullptr);

/// Number of EGL devices and whether the one at `index` is hardware (not
/// Mesa's software device); used to skip GPU tests with a reason.
struct EglDeviceInfo {
  int index = 0;
  std::string extensions;  ///< the device's extension string
  bool software = false;   ///< EGL_MESA_device_software
};
/// Lists the EGL devices; empty when EGL or the device extensions are missing.
std::vector<EglDeviceInfo> listEglDevices();

}  // namespace liondance
