// Headless OpenGL through EGL, without any surface: eglMakeCurrent with EGL_NO_SURFACE
// (EGL_KHR_surfaceless_context), all rendering into framebuffer objects. Three ways to a
// display, tried in this order unless SVOGI_EGL_PLATFORM forces one:
//  - device (EGL_EXT_platform_device + eglQueryDevicesEXT), first only when it lists a real
//    GPU (NVIDIA's driver, headless GPUs), so that Mesa installed beside it is not chosen;
//  - surfaceless (EGL_MESA_platform_surfaceless): Mesa, llvmpipe included, no X or DRM needed;
//  - device again, for Mesa's software device, when no real GPU was listed;
//  - default: eglGetDisplay(EGL_DEFAULT_DISPLAY), whatever the EGL vendor makes of it.
// A platform that fails (no display, no 4.5 core context) hands over to the next one, and
// the error, if all fail, lists why each did.
#include "core/error.hpp"
#include "gpu/platform/context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string_view>
#include <vector>

namespace svogi {

namespace {

std::string eglErrorName(EGLint error) {
    switch (error) {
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
        default:
            return fmt::format("EGL error 0x{:04x}", error);
    }
}

/// Throws with the failed call and the EGL error it left.
[[noreturn]] void throwEglError(std::string_view call) {
    throw Error(fmt::format("{} failed: {}", call, eglErrorName(eglGetError())));
}

bool hasExtension(const char* extensions, std::string_view name) {
    if (extensions == nullptr) {
        return false;
    }
    // Whole words only: "EGL_KHR_debug" must not match "EGL_KHR_debug_foo".
    std::string_view all(extensions);
    for (std::size_t pos = all.find(name); pos != std::string_view::npos;
         pos = all.find(name, pos + 1)) {
        const bool startOk = pos == 0 || all[pos - 1] == ' ';
        const std::size_t end = pos + name.size();
        const bool endOk = end == all.size() || all[end] == ' ';
        if (startOk && endOk) {
            return true;
        }
    }
    return false;
}

template <typename Proc>
Proc eglProc(const char* name) {
    auto* proc = reinterpret_cast<Proc>(eglGetProcAddress(name));
    SVOGI_CHECK(proc != nullptr, "eglGetProcAddress(\"{}\") returned null", name);
    return proc;
}

/// EGL displays are per-process singletons and eglTerminate invalidates every context on
/// one, so a display is terminated only when its last svogi context goes.
class DisplayRefs {
  public:
    static void acquire(EGLDisplay display) {
        std::lock_guard lock(mutex());
        ++counts()[display];
    }
    static void release(EGLDisplay display) {
        std::lock_guard lock(mutex());
        auto it = counts().find(display);
        if (it != counts().end() && --it->second == 0) {
            counts().erase(it);
            eglTerminate(display);
        }
    }

  private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static std::map<EGLDisplay, int>& counts() {
        static std::map<EGLDisplay, int> c;
        return c;
    }
};

/// An initialised display, with what it was made from.
struct DisplayChoice {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string platform;
    std::string device;
};

/// Terminates a display that was initialised here, unless a context adopted it.
struct DisplayGuard {
    EGLDisplay display = EGL_NO_DISPLAY;
    bool adopted = false;
    ~DisplayGuard() {
        if (display != EGL_NO_DISPLAY && !adopted) {
            DisplayRefs::release(display);
        }
    }
};

EGLDisplay initialize(EGLDisplay display, std::string_view what) {
    if (display == EGL_NO_DISPLAY) {
        throw Error(fmt::format("{}: no EGL display ({})", what, eglErrorName(eglGetError())));
    }
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        throw Error(fmt::format("{}: eglInitialize failed: {}", what, eglErrorName(eglGetError())));
    }
    DisplayRefs::acquire(display);
    return display;
}

DisplayChoice openSurfaceless(const char* clientExtensions) {
    SVOGI_CHECK(hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"),
                "the EGL client has no EGL_MESA_platform_surfaceless");
    auto getPlatformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    EGLDisplay display =
        getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    return {initialize(display, "EGL surfaceless platform"), "surfaceless", ""};
}

std::string describeDevice(EGLDeviceEXT device) {
    auto queryDeviceString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    const char* extensions = queryDeviceString(device, EGL_EXTENSIONS);
    if (hasExtension(extensions, "EGL_MESA_device_software")) {
        return "software (Mesa)";
    }
    if (hasExtension(extensions, "EGL_EXT_device_drm")) {
        if (const char* node = queryDeviceString(device, EGL_DRM_DEVICE_FILE_EXT)) {
            return node;
        }
    }
    eglGetError();  // A failed string query must not be reported by a later call.
    return extensions ? fmt::format("extensions: {}", extensions) : "unnamed";
}

// True when the device platform lists a device that is not Mesa's software rasterizer.
bool hasHardwareDevice(const char* clientExtensions) {
    if (!hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        return false;
    }
    auto queryDevices = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto queryDeviceString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    EGLint count = 0;
    if (queryDevices(0, nullptr, &count) != EGL_TRUE || count <= 0) {
        eglGetError();
        return false;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    if (queryDevices(count, devices.data(), &count) != EGL_TRUE) {
        eglGetError();
        return false;
    }
    devices.resize(static_cast<std::size_t>(count));
    return std::any_of(devices.begin(), devices.end(), [&](EGLDeviceEXT d) {
        return !hasExtension(queryDeviceString(d, EGL_EXTENSIONS), "EGL_MESA_device_software");
    });
}

DisplayChoice openDevice(const char* clientExtensions) {
    SVOGI_CHECK(hasExtension(clientExtensions, "EGL_EXT_platform_device"),
                "the EGL client has no EGL_EXT_platform_device");
    auto queryDevices = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto queryDeviceString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    auto getPlatformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    EGLint count = 0;
    if (queryDevices(0, nullptr, &count) != EGL_TRUE) {
        throwEglError("eglQueryDevicesEXT");
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    if (count == 0 || queryDevices(count, devices.data(), &count) != EGL_TRUE) {
        throw Error(fmt::format("eglQueryDevicesEXT found no EGL device ({})",
                                eglErrorName(eglGetError())));
    }
    devices.resize(static_cast<std::size_t>(count));
    // A real GPU before Mesa's software device, which glvnd lists alongside NVIDIA's.
    std::stable_partition(devices.begin(), devices.end(), [&](EGLDeviceEXT d) {
        return !hasExtension(queryDeviceString(d, EGL_EXTENSIONS), "EGL_MESA_device_software");
    });
    std::string failures;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        try {
            EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            return {initialize(display, fmt::format("EGL device {}", i)), "device",
                    describeDevice(devices[i])};
        } catch (const Error& e) {
            failures += fmt::format("{}{}", failures.empty() ? "" : "; ", e.what());
        }
    }
    throw Error(fmt::format("no EGL device could be initialised: {}", failures));
}

DisplayChoice openDefault() {
    return {initialize(eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display"), "default", ""};
}

class EglContext final : public GpuContext {
  public:
    EglContext(const ContextOptions& options, DisplayChoice choice)
        : m_display(choice.display), m_options(options) {
        m_backend.api = "EGL";
        m_backend.platform = choice.platform;
        m_backend.device = choice.device;
        DisplayGuard guard{m_display};
        const std::string how = fmt::format("EGL {} platform", choice.platform);
        const char* vendor = eglQueryString(m_display, EGL_VENDOR);
        const char* version = eglQueryString(m_display, EGL_VERSION);
        m_backend.vendor = vendor ? vendor : "";
        m_backend.version = version ? version : "";
        const char* extensions = eglQueryString(m_display, EGL_EXTENSIONS);
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
            throw Error(
                fmt::format("{}: eglBindAPI(EGL_OPENGL_API) failed: {} (the EGL "
                            "vendor '{}' offers no desktop OpenGL)",
                            how, eglErrorName(eglGetError()), m_backend.vendor));
        }
        int eglMajor = 0;
        int eglMinor = 0;
        std::sscanf(m_backend.version.c_str(), "%d.%d", &eglMajor, &eglMinor);
        const bool canAskVersion = hasExtension(extensions, "EGL_KHR_create_context") ||
                                   std::pair{eglMajor, eglMinor} >= std::pair{1, 5};
        SVOGI_CHECK(canAskVersion,
                    "{}: EGL {} without EGL_KHR_create_context cannot ask for "
                    "OpenGL {}.{} core",
                    how, m_backend.version, options.major, options.minor);
        const bool surfaceless = hasExtension(extensions, "EGL_KHR_surfaceless_context");

        // clang-format off
        const EGLint configAttributes[] = {
            EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
            // A mask of 0 matches every config: no surface is drawn to.
            EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
            EGL_NONE};
        // clang-format on
        EGLConfig config = nullptr;
        EGLint configCount = 0;
        if (eglChooseConfig(m_display, configAttributes, &config, 1, &configCount) != EGL_TRUE ||
            configCount == 0) {
            if (!surfaceless || !hasExtension(extensions, "EGL_KHR_no_config_context")) {
                throw Error(fmt::format("{}: no EGL config renders desktop OpenGL ({})", how,
                                        eglErrorName(eglGetError())));
            }
            config = EGL_NO_CONFIG_KHR;
        }

        // clang-format off
        const EGLint contextAttributes[] = {
            EGL_CONTEXT_MAJOR_VERSION_KHR, options.major,
            EGL_CONTEXT_MINOR_VERSION_KHR, options.minor,
            EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
            EGL_CONTEXT_FLAGS_KHR, options.debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0,
            EGL_NONE};
        // clang-format on
        m_context = eglCreateContext(m_display, config, EGL_NO_CONTEXT, contextAttributes);
        if (m_context == EGL_NO_CONTEXT) {
            const std::string error = eglErrorName(eglGetError());
            throw Error(
                fmt::format("{}: eglCreateContext for OpenGL {}.{} core{} failed: {}; "
                            "without version attributes the driver gives: {}",
                            how, options.major, options.minor, options.debug ? " (debug)" : "",
                            error, probeDefaultContext(config, surfaceless)));
        }
        if (!surfaceless) {
            // Without EGL_KHR_surfaceless_context a context needs some surface to be current.
            const EGLint pbufferAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            m_surface = eglCreatePbufferSurface(m_display, config, pbufferAttributes);
            if (m_surface == EGL_NO_SURFACE) {
                const std::string error = eglErrorName(eglGetError());
                eglDestroyContext(m_display, m_context);
                throw Error(
                    fmt::format("{}: eglCreatePbufferSurface (needed without "
                                "EGL_KHR_surfaceless_context) failed: {}",
                                how, error));
            }
        }
        guard.adopted = true;
        try {
            makeCurrent();
            detail::verifyCurrentContext(options, how);
        } catch (...) {
            destroy();
            throw;
        }
    }

    ~EglContext() override { destroy(); }

    void makeCurrent() override {
        if (eglMakeCurrent(m_display, m_surface, m_surface, m_context) != EGL_TRUE) {
            throwEglError("eglMakeCurrent");
        }
    }
    void swapBuffers() override {}
    bool isHeadless() const override { return true; }
    bool shouldClose() const override { return false; }
    void pollEvents() override {}
    std::pair<int, int> framebufferSize() const override {
        return {m_options.width, m_options.height};
    }
    void* nativeWindow() const override { return nullptr; }
    const ContextBackend& backend() const override { return m_backend; }

  private:
    /// What the driver makes without version attributes, to say why 4.5 core failed.
    std::string probeDefaultContext(EGLConfig config, bool surfaceless) {
        if (!surfaceless) {
            return "(not probed: no EGL_KHR_surfaceless_context)";
        }
        EGLContext probe = eglCreateContext(m_display, config, EGL_NO_CONTEXT, nullptr);
        if (probe == EGL_NO_CONTEXT) {
            return fmt::format("no context either ({})", eglErrorName(eglGetError()));
        }
        std::string found = "(could not make it current)";
        if (eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, probe) == EGL_TRUE) {
            found = detail::describeCurrentContext();
            eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        eglDestroyContext(m_display, probe);
        return found;
    }

    void destroy() {
        if (m_display == EGL_NO_DISPLAY) {
            return;
        }
        if (m_context != EGL_NO_CONTEXT && eglGetCurrentContext() == m_context) {
            eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        if (m_surface != EGL_NO_SURFACE) {
            eglDestroySurface(m_display, m_surface);
            m_surface = EGL_NO_SURFACE;
        }
        if (m_context != EGL_NO_CONTEXT) {
            eglDestroyContext(m_display, m_context);
            m_context = EGL_NO_CONTEXT;
        }
        DisplayRefs::release(m_display);
        m_display = EGL_NO_DISPLAY;
    }

    EGLDisplay m_display = EGL_NO_DISPLAY;
    EGLContext m_context = EGL_NO_CONTEXT;
    EGLSurface m_surface = EGL_NO_SURFACE;
    ContextOptions m_options;
    ContextBackend m_backend;
};

}  // namespace

namespace {

/// The caller's current context, put back when creation fails (the probe, and the failed
/// contexts, were made current on the way).
class CurrentContextRestorer {
  public:
    CurrentContextRestorer()
        : m_display(eglGetCurrentDisplay()),
          m_draw(eglGetCurrentSurface(EGL_DRAW)),
          m_read(eglGetCurrentSurface(EGL_READ)),
          m_context(eglGetCurrentContext()) {}
    void restore() const {
        if (m_context != EGL_NO_CONTEXT && eglGetCurrentContext() != m_context) {
            eglMakeCurrent(m_display, m_draw, m_read, m_context);
        }
    }

  private:
    EGLDisplay m_display;
    EGLSurface m_draw;
    EGLSurface m_read;
    EGLContext m_context;
};

}  // namespace

std::unique_ptr<GpuContext> createHeadlessContext(const ContextOptions& options) {
    const CurrentContextRestorer previous;
    // Client extensions (EGL 1.5 / EGL_EXT_client_extensions); null on very old EGL.
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (clientExtensions == nullptr) {
        eglGetError();  // Clear the EGL_BAD_DISPLAY this leaves on such EGLs.
    }
    std::vector<std::string> platforms;
    const char* forced = std::getenv("SVOGI_EGL_PLATFORM");
    if (forced != nullptr && *forced != '\0') {
        const std::string_view name(forced);
        SVOGI_CHECK(name == "surfaceless" || name == "device" || name == "default",
                    "SVOGI_EGL_PLATFORM='{}': expected surfaceless, device or default", name);
        platforms.emplace_back(name);
    } else {
        // A GPU first: on a machine with both NVIDIA's driver and Mesa, the surfaceless
        // platform would give llvmpipe, so the device platform goes first when it lists a
        // device that is not Mesa's software one.
        const bool hardware = hasHardwareDevice(clientExtensions);
        if (hardware) {
            platforms.emplace_back("device");
        }
        if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
            platforms.emplace_back("surfaceless");
        }
        if (!hardware && hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
            platforms.emplace_back("device");
        }
        platforms.emplace_back("default");
    }
    std::string failures;
    for (const std::string& platform : platforms) {
        try {
            DisplayChoice choice = platform == "surfaceless" ? openSurfaceless(clientExtensions)
                                   : platform == "device"    ? openDevice(clientExtensions)
                                                             : openDefault();
            auto context = std::make_unique<EglContext>(options, std::move(choice));
            spdlog::debug("headless context on the EGL {} platform ({})", platform,
                          context->backend().vendor);
            return context;
        } catch (const Error& e) {
            previous.restore();
            spdlog::debug("EGL {} platform: {}", platform, e.what());
            failures += fmt::format("\n  {}: {}", platform, e.what());
        }
    }
    throw Error(fmt::format(
        "no headless OpenGL {}.{} core context{}:{}", options.major, options.minor,
        forced ? fmt::format(" (SVOGI_EGL_PLATFORM={})", forced) : std::string(), failures));
}

}  // namespace svogi
