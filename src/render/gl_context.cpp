// EGL set-up for headless rendering: surfaceless Mesa first, then the EGL device platform.
#include "render/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <string_view>
#include <vector>

namespace gamecomic::render {

namespace {

constexpr const char* kPackageAdvice =
    "install a headless OpenGL driver (Debian packages libegl-mesa0 and libgl1-mesa-dri, "
    "which give Mesa's llvmpipe software renderer)";

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    default:
      return "EGL error " + std::to_string(error);
  }
}

bool hasClientExtension(std::string_view name) {
  const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!extensions) return false;
  std::string_view all(extensions);
  size_t start = 0;
  while (start < all.size()) {
    size_t end = all.find(' ', start);
    if (end == std::string_view::npos) end = all.size();
    if (all.substr(start, end - start) == name) return true;
    start = end + 1;
  }
  return false;
}

// Tries to get a current OpenGL 3.3+ core context on one display; on failure says why in
// `why` and leaves nothing initialized.
bool tryDisplay(EGLDisplay display, EGLContext& context, std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why = "no display (" + eglErrorName(eglGetError()) + ")";
    return false;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    why = "eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = "no desktop OpenGL API (" + eglErrorName(eglGetError()) + ")";
    return false;
  }
  // Pbuffer configs are what device and surfaceless displays offer; no surface is made.
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  const bool noConfigOk = epoxy_has_egl_extension(display, "EGL_KHR_no_config_context");
  if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount == 0) {
    if (!noConfigOk) {
      why = "no OpenGL-capable EGL config";
      return false;
    }
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
  context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) {
    why = "no OpenGL 3.3 core context (" + eglErrorName(eglGetError()) + ")";
    return false;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    why = "cannot make a context current without a surface (" + eglErrorName(eglGetError()) + ")";
    eglDestroyContext(display, context);
    return false;
  }
  return true;
}

}  // namespace

// Displays are never terminated: EGL hands every caller the same display for the same
// platform, and terminating it would pull the rug from under another context.
struct GlContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

GlContext::GlContext() : state_(std::make_unique<State>()) {
  if (!eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)) {
    throw GlUnavailableError(std::string("cannot render: no EGL driver is installed; ") +
                             kPackageAdvice);
  }
  if (!hasClientExtension("EGL_EXT_platform_base")) {
    throw GlUnavailableError(
        std::string(
            "cannot render: the EGL library has no platform extension (EGL_EXT_platform_base); ") +
        kPackageAdvice);
  }
  std::vector<std::string> attempts;
  std::string platform;
  // A GPU's EGL device first (hardware rendering where the machine has one), then Mesa's
  // surfaceless platform, then any other device (software ones).
  std::vector<EGLDeviceEXT> hardware, software;
  if (hasClientExtension("EGL_EXT_device_enumeration") &&
      hasClientExtension("EGL_EXT_device_query") && hasClientExtension("EGL_EXT_platform_device")) {
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count > 0 ? count : 0));
    if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
    devices.resize(static_cast<size_t>(count > 0 ? count : 0));
    for (EGLDeviceEXT device : devices) {
      const char* extensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
      const bool isSoftware =
          extensions &&
          std::string_view(extensions).find("EGL_MESA_device_software") != std::string_view::npos;
      (isSoftware ? software : hardware).push_back(device);
    }
    if (devices.empty()) attempts.push_back("EGL device platform: no device");
  } else {
    attempts.push_back("EGL device platform: not offered");
  }
  auto tryDevices = [&](const std::vector<EGLDeviceEXT>& devices, const char* kind) {
    for (size_t i = 0; i < devices.size() && state_->display == EGL_NO_DISPLAY; ++i) {
      EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      std::string why;
      if (tryDisplay(display, state_->context, why)) {
        state_->display = display;
        platform = std::string(kind) + " EGL device " + std::to_string(i);
      } else {
        attempts.push_back(std::string(kind) + " EGL device " + std::to_string(i) + ": " + why);
      }
    }
  };
  tryDevices(hardware, "hardware");
  if (state_->display == EGL_NO_DISPLAY) {
    if (hasClientExtension("EGL_MESA_platform_surfaceless")) {
      EGLDisplay display =
          eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      std::string why;
      if (tryDisplay(display, state_->context, why)) {
        state_->display = display;
        platform = "surfaceless";
      } else {
        attempts.push_back("surfaceless platform: " + why);
      }
    } else {
      attempts.push_back("surfaceless platform: not offered (EGL_MESA_platform_surfaceless)");
    }
  }
  if (state_->display == EGL_NO_DISPLAY) tryDevices(software, "software");
  if (state_->display == EGL_NO_DISPLAY) {
    std::string message = "cannot render: no EGL display gives an OpenGL 3.3 core context (";
    for (size_t i = 0; i < attempts.size(); ++i) message += (i ? "; " : "") + attempts[i];
    throw GlUnavailableError(message + "); " + kPackageAdvice);
  }
  if (epoxy_gl_version() < 33) {
    eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(state_->display, state_->context);
    throw GlUnavailableError(std::string("cannot render: the OpenGL context is older than 3.3; ") +
                             kPackageAdvice);
  }
  description_ = std::string("OpenGL ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) +
                 ", " + reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ", " + platform;
}

GlContext::~GlContext() {
  if (state_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(state_->display, state_->context);
  }
}

void GlContext::makeCurrent() {
  eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state_->context);
}

}  // namespace gamecomic::render
