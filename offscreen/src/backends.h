#pragma once
// The back ends behind GlContext (context.h). Each function creates a context,
// makes it current and loads GL, or throws std::runtime_error saying why,
// with the API's own error code.

#include <memory>
#include <string>

#include "context.h"

namespace liondance::detail {

std::unique_ptr<GlContext> createOsmesaContext();
/// EGL on the device platform, device `index` of EGL_EXT_device_enumeration.
std::unique_ptr<GlContext> createEglDeviceContext(int index);
/// EGL on Mesa's surfaceless platform.
std::unique_ptr<GlContext> createEglSurfacelessContext();

/// Loads GL through `context` if another context's entry points are loaded.
void loadGlFor(const GlContext& context);
/// Called by a context being destroyed.
void forgetGl(const GlContext& context);

}  // namespace liondance::detail
