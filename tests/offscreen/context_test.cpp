// Back ends: each CPU back end starts and reports llvmpipe; auto's choice;
// errors name the API's failure; the GPU path runs only where a GPU exists.

#include "context.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "liondance/base/input_error.h"
#include "test_support.h"

namespace liondance {
namespace {

/// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_)
      setenv(name_, old_.c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

bool hasHardwareEglDevice() {
  for (const EglDeviceInfo& d : listEglDevices())
    if (!d.software) return true;
  return false;
}

TEST(ContextValidity, BackendNames) {
  EXPECT_EQ(parseBackend("auto", "--backend"), Backend::kAuto);
  EXPECT_EQ(parseBackend("osmesa", "--backend"), Backend::kOsmesa);
  EXPECT_EQ(parseBackend("egl", "--backend"), Backend::kEgl);
  EXPECT_THROW(parseBackend("vulkan", "--backend"), InputError);
  EXPECT_STREQ(toString(Backend::kEgl), "egl");
}

TEST(ContextValidity, MissingDeviceSaysWhichAndHowMany) {
  ContextRequest request;
  request.backend = Backend::kEgl;
  request.device = 99;
  try {
    createContext(request);
    FAIL() << "device 99 started";
  } catch (const InputError&) {
    FAIL() << "a missing device is a runtime failure, not bad input";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("EGL device 99 does not exist"), std::string::npos) << e.what();
  }
}

TEST(ContextValidity, ExplicitDeviceIsNotSilentlyReplaced) {
  // auto with --device must not fall back to surfaceless or OSMesa.
  ContextRequest request;
  request.backend = Backend::kAuto;
  request.device = 99;
  EXPECT_THROW(createContext(request), std::runtime_error);
}

TEST(ContextValidity, EnvironmentDeviceMustBeAnIndex) {
  ScopedEnv env("LIONDANCE_EGL_DEVICE", "first");
  EXPECT_THROW(createContext(ContextRequest{}), InputError);
}

class CpuBackend : public ::testing::TestWithParam<Backend> {};

TEST_P(CpuBackend, StartsWithCoreProfileOnLlvmpipe) {
  ContextRequest request;
  request.backend = GetParam();
  std::unique_ptr<GlContext> context = createContext(request);
  EXPECT_EQ(context->name(), GetParam() == Backend::kOsmesa ? "osmesa" : "egl-surfaceless");
  EXPECT_NE(context->renderer().find("llvmpipe"), std::string::npos) << context->renderer();
  EXPECT_NE(context->version().find("Core"), std::string::npos) << context->version();
  context->makeCurrent();
}

INSTANTIATE_TEST_SUITE_P(Offscreen, CpuBackend, ::testing::ValuesIn(test::cpuBackends()), test::backendName);

TEST(ContextAuto, PrefersHardwareEglThenSurfaceless) {
  std::string log;
  std::unique_ptr<GlContext> context = createContext(ContextRequest{}, &log);
  if (hasHardwareEglDevice())
    EXPECT_EQ(context->name().rfind("egl-device", 0), 0u) << context->name();
  else
    EXPECT_EQ(context->name(), "egl-surfaceless") << log;
}

TEST(ContextAuto, BadEnvironmentDeviceFallsBack) {
  // The environment states a preference: auto goes on to surfaceless.
  ScopedEnv env("LIONDANCE_EGL_DEVICE", "99");
  std::string log;
  std::unique_ptr<GlContext> context = createContext(ContextRequest{}, &log);
  EXPECT_NE(log.find("EGL device 99 does not exist"), std::string::npos) << log;
  EXPECT_EQ(context->name(), "egl-surfaceless");
}

TEST(ContextEglDevice, DevicePlatformRunsOnAnyListedDevice) {
  // Mesa lists its software device too: the device platform's code path
  // (enumeration, eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT), no surface)
  // runs here even without a GPU.
  const std::vector<EglDeviceInfo> devices = listEglDevices();
  if (devices.empty()) GTEST_SKIP() << "EGL lists no devices (no EGL_EXT_device_enumeration)";
  ContextRequest request;
  request.backend = Backend::kEgl;
  request.device = devices.back().index;
  std::unique_ptr<GlContext> context = createContext(request);
  EXPECT_EQ(context->name(), "egl-device " + std::to_string(devices.back().index));
  EXPECT_FALSE(context->renderer().empty());
}

TEST(ContextGpu, EglDeviceOnHardware) {
  if (!hasHardwareEglDevice())
    GTEST_SKIP() << "no hardware EGL device (EGL_EXT_device_enumeration lists only software)";
  int index = -1;
  for (const EglDeviceInfo& d : listEglDevices())
    if (!d.software && index < 0) index = d.index;
  ContextRequest request;
  request.backend = Backend::kEgl;
  request.device = index;
  std::unique_ptr<GlContext> context = createContext(request);
  EXPECT_EQ(context->name(), "egl-device " + std::to_string(index));
  EXPECT_EQ(context->renderer().find("llvmpipe"), std::string::npos) << context->renderer();
}

}  // namespace
}  // namespace liondance
