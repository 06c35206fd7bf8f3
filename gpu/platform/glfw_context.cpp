// Windowed OpenGL through GLFW, for the interactive viewer. GLFW is initialised with the
// first window and terminated with the last, so a program that never opens a window never
// needs a display server.
#include "core/error.hpp"
#include "gpu/platform/context.hpp"

#define GLFW_INCLUDE_NONE  // epoxy is the only GL header.
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <mutex>

namespace svogi {

namespace {

/// The most recent GLFW error, for the messages of the exceptions thrown here.
std::string lastGlfwError() {
    const char* description = nullptr;
    const int code = glfwGetError(&description);
    if (code == GLFW_NO_ERROR) {
        return "no GLFW error reported";
    }
    return fmt::format("GLFW error 0x{:05x}: {}", code, description ? description : "");
}

/// Counts live windows: glfwInit with the first, glfwTerminate after the last.
class GlfwLibrary {
  public:
    static void acquire() {
        std::lock_guard lock(mutex());
        if (count() == 0) {
            glfwSetErrorCallback([](int code, const char* description) {
                spdlog::debug("GLFW error 0x{:05x}: {}", code, description);
            });
            if (glfwInit() != GLFW_TRUE) {
                throw Error(
                    fmt::format("glfwInit failed ({}); a window needs a display "
                                "server, use a headless context otherwise",
                                lastGlfwError()));
            }
        }
        ++count();
    }
    static void release() {
        std::lock_guard lock(mutex());
        if (--count() == 0) {
            glfwTerminate();
        }
    }

  private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static int& count() {
        static int c = 0;
        return c;
    }
};

class GlfwContext final : public GpuContext {
  public:
    explicit GlfwContext(const ContextOptions& options) {
        GlfwLibrary::acquire();
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, options.major);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, options.minor);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
        const int width = options.width > 0 ? options.width : 1280;
        const int height = options.height > 0 ? options.height : 720;
        const std::string title = options.title.empty() ? "svogi" : options.title;
        m_window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
        if (m_window == nullptr) {
            const std::string error = lastGlfwError();
            GlfwLibrary::release();
            throw Error(
                fmt::format("GLFW: could not create a {}x{} window with OpenGL {}.{} "
                            "core{}: {}",
                            width, height, options.major, options.minor,
                            options.debug ? " (debug)" : "", error));
        }
        m_backend.api = "GLFW";
        m_backend.platform = "glfw";
        m_backend.vendor = glfwGetVersionString();
        try {
            makeCurrent();
            detail::verifyCurrentContext(options, "GLFW");
        } catch (...) {
            glfwDestroyWindow(m_window);
            GlfwLibrary::release();
            throw;
        }
    }

    ~GlfwContext() override {
        if (glfwGetCurrentContext() == m_window) {
            glfwMakeContextCurrent(nullptr);
        }
        glfwDestroyWindow(m_window);
        GlfwLibrary::release();
    }

    void makeCurrent() override { glfwMakeContextCurrent(m_window); }
    void swapBuffers() override { glfwSwapBuffers(m_window); }
    bool isHeadless() const override { return false; }
    bool shouldClose() const override { return glfwWindowShouldClose(m_window) == GLFW_TRUE; }
    void pollEvents() override { glfwPollEvents(); }
    std::pair<int, int> framebufferSize() const override {
        int width = 0;
        int height = 0;
        glfwGetFramebufferSize(m_window, &width, &height);
        return {width, height};
    }
    void* nativeWindow() const override { return m_window; }
    const ContextBackend& backend() const override { return m_backend; }

  private:
    GLFWwindow* m_window = nullptr;
    ContextBackend m_backend;
};

}  // namespace

std::unique_ptr<GpuContext> createWindowedContext(const ContextOptions& options) {
    return std::make_unique<GlfwContext>(options);
}

}  // namespace svogi
