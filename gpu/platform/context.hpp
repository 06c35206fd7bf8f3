#pragma once
// An OpenGL 4.5 core context: headless through EGL (tests, batch renders, benchmarks; all
// rendering goes into framebuffer objects) or windowed through GLFW (the viewer). Creation
// verifies that the driver really gave the requested version and profile, and throws
// svogi::Error saying what was asked for and what was found when it did not.

#include <memory>
#include <string>
#include <utility>

namespace svogi {

/// What to ask the driver for.
struct ContextOptions {
    int major = 4;  ///< Minimum OpenGL major version (core profile).
    int minor = 5;  ///< Minimum OpenGL minor version.
    /// Debug context, with KHR_debug output routed to spdlog (see debug_output.hpp).
    bool debug = true;
    int width = 0;      ///< Window width in screen coordinates (0: a default); headless: unused.
    int height = 0;     ///< Window height (0: a default); headless: unused.
    std::string title;  ///< Window title (empty: "svogi").
};

/// How the context was made: the window-system API, its platform and its vendor.
struct ContextBackend {
    std::string api;       ///< "EGL" or "GLFW".
    std::string platform;  ///< EGL: "surfaceless", "device" or "default"; GLFW: "glfw".
    std::string vendor;    ///< EGL_VENDOR, or GLFW's version string.
    std::string version;   ///< EGL_VERSION, or empty.
    std::string device;    ///< EGL device platform: "software (Mesa)", or the DRM node.
};

/// A current-able OpenGL context. Not copyable or movable: GL objects refer to it.
class GpuContext {
  public:
    GpuContext() = default;
    GpuContext(const GpuContext&) = delete;
    GpuContext& operator=(const GpuContext&) = delete;
    virtual ~GpuContext() = default;

    /// Makes this context current on the calling thread.
    virtual void makeCurrent() = 0;
    /// Presents the back buffer (windowed); a no-op headless.
    virtual void swapBuffers() = 0;
    /// True for EGL contexts without a window.
    virtual bool isHeadless() const = 0;
    /// True once the user asked to close the window; always false headless.
    virtual bool shouldClose() const = 0;
    /// Processes window events (windowed); a no-op headless.
    virtual void pollEvents() = 0;
    /// Size in pixels of the default framebuffer; headless: the options' size (no default
    /// framebuffer exists, render into a Framebuffer).
    virtual std::pair<int, int> framebufferSize() const = 0;
    /// The GLFWwindow* for the viewer's input handling; nullptr headless.
    virtual void* nativeWindow() const = 0;
    /// How the context was made.
    virtual const ContextBackend& backend() const = 0;
};

/// An EGL context without any surface. The EGL platform is surfaceless when available, else
/// the device platform (NVIDIA), else the default display; the environment variable
/// SVOGI_EGL_PLATFORM=surfaceless|device|default forces one. The context is current on
/// return.
std::unique_ptr<GpuContext> createHeadlessContext(const ContextOptions& options = {});

/// A GLFW window with its context, current on return.
std::unique_ptr<GpuContext> createWindowedContext(const ContextOptions& options = {});

namespace detail {
/// Checks the current context against the options (version, core profile) and enables debug
/// output when asked for. Throws svogi::Error naming what was asked for and what was found.
/// `how` names the creator for the message (e.g. "EGL surfaceless").
void verifyCurrentContext(const ContextOptions& options, const std::string& how);
/// "OpenGL <version> (<profile>) from <renderer>" for the current context.
std::string describeCurrentContext();
}  // namespace detail

}  // namespace svogi
