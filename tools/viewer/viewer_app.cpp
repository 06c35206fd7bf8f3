#include "tools/viewer/viewer_app.hpp"

#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/output_files.hpp"
#include "core/viewer/view_script.hpp"
#include "gpu/frame/present.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/debug_output.hpp"
#include "tools/viewer/viewer_panel.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>

namespace svogi::viewer {

namespace {

using Clock = std::chrono::steady_clock;

// Writes what happens as an input script: each command as it is applied, and the frames
// between them as `frames N`.
class Recorder {
  public:
    explicit Recorder(const std::string& path) : m_path(path) {
        if (path.empty())
            return;
        m_file.open(path);
        SVOGI_CHECK(m_file.good(), "--record {}: cannot write the file", path);
        m_file << "# svogi view input script, recorded (replay: svogi view SCENE --script " << path
               << ")\n";
    }
    void command(const ViewCommand& c) {
        if (!m_file.is_open())
            return;
        flushFrames();
        m_file << formatViewCommand(c) << "\n";
    }
    void frame() { ++m_frames; }
    void close() {
        if (!m_file.is_open())
            return;
        // No `quit`: a replay ends where the recording did and the viewer goes on (or quits
        // after --frames).
        flushFrames();
        m_file.close();  // written as it goes (a crash keeps it), so checked here at the end
        SVOGI_CHECK(!m_file.fail(), "--record {}: cannot write the file", m_path);
        std::printf("wrote %s\n", m_path.c_str());
    }

  private:
    void flushFrames() {
        if (m_frames > 0)
            m_file << "frames " << m_frames << "\n";
        m_frames = 0;
    }
    std::string m_path;
    std::ofstream m_file;
    int m_frames = 0;
};

// The window as shown (panel included), from the back buffer before the swap.
void writeWindowShot(const std::string& path, int width, int height) {
    std::vector<unsigned char> rgba(static_cast<std::size_t>(width) *
                                    static_cast<std::size_t>(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadnPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgba.size()),
                  rgba.data());
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const unsigned char* p =
                &rgba[(static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) +
                       static_cast<std::size_t>(x)) *
                      4];
            // The bytes are sRGB already; the PNG writer encodes linear values, exactly back.
            image.at(x, y) = glm::vec4(srgbToLinear(p[0] / 255.0f), srgbToLinear(p[1] / 255.0f),
                                       srgbToLinear(p[2] / 255.0f), 1.0f);
        }
    writeImage(path, image);
    std::printf("wrote %s (%dx%d, the window)\n", path.c_str(), width, height);
}

void writeRender(ViewSession& session, const std::string& path) {
    const Image image = session.readImage();
    SVOGI_CHECK(image.isFinite(), "the rendered image has NaN or infinite pixels");
    writeImage(path, image);
    std::printf("wrote %s (%dx%d)\n", path.c_str(), image.width(), image.height());
}

struct FrameRecord {
    double ms = 0.0;
    bool moving = false;
    bool rendered = false;
    int width = 0, height = 0;
};

double median(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void writeStats(const std::string& path, const std::vector<FrameRecord>& frames,
                ViewSession& session) {
    std::vector<double> moving, still;
    for (const FrameRecord& f : frames)
        if (f.rendered)
            (f.moving ? moving : still).push_back(f.ms);
    auto mean = [](const std::vector<double>& v) {
        return v.empty() ? 0.0
                         : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    };
    const auto [mw, mh] = session.movingSize();
    const auto [fw, fh] = session.fullSize();
    nlohmann::json j = {{"frames", frames.size()},
                        {"window", {fw, fh}},
                        {"moving_trace_size", {mw, mh}},
                        {"moving_frames", moving.size()},
                        {"moving_ms_mean", mean(moving)},
                        {"moving_ms_median", median(moving)},
                        {"moving_fps", moving.empty() ? 0.0 : 1000.0 / mean(moving)},
                        {"still_frames", still.size()},
                        {"still_ms_mean", mean(still)},
                        {"options", session.options().render.toJson()}};
    nlohmann::json all = nlohmann::json::array();
    for (const FrameRecord& f : frames)
        all.push_back({{"ms", f.ms},
                       {"moving", f.moving},
                       {"rendered", f.rendered},
                       {"trace", {f.width, f.height}}});
    j["frame_times"] = all;
    for (const VolumeKind kind : {VolumeKind::Dense, VolumeKind::Octree})
        if (session.hasPipeline(kind))
            j["stages"][toString(kind)] = session.pipeline(kind).timer().toJson();
    writeFileAtomically(path, j.dump(2) + "\n");
    std::printf("wrote %s: %zu moving frames, %.1f ms mean (%.1f fps) at %dx%d\n", path.c_str(),
                moving.size(), mean(moving), moving.empty() ? 0.0 : 1000.0 / mean(moving), mw, mh);
}

std::unique_ptr<GpuContext> openWindow(const ViewerOptions& o) {
    ContextOptions c;
    c.width = o.session.render.width;
    c.height = o.session.render.height;
    c.title = "svogi view";
    try {
        return createWindowedContext(c);
    } catch (const Error& e) {
        const char* display = std::getenv("DISPLAY");
        throw Error(fmt::format(
            "svogi view: cannot open an OpenGL 4.5 window ({}{}): {}; render without a window "
            "with `svogi render SCENE --out image.png` (the same options)",
            display != nullptr && *display != '\0' ? "DISPLAY=" : "DISPLAY is not set",
            display != nullptr ? display : "", e.what()));
    }
}

// The pivot of the orbit under way: picked where the left drag started and kept to its end, so
// that the point grabbed stays under the cursor's start.
struct OrbitDrag {
    bool active = false;
    glm::vec3 pivot{0.0f};
};

// The cursor as fractions of the window from its top left.
glm::vec2 cursorFraction(GLFWwindow* window, double x, double y) {
    int w = 0, h = 0;
    glfwGetWindowSize(window, &w, &h);
    return {static_cast<float>(x) / static_cast<float>(std::max(w, 1)),
            static_cast<float>(y) / static_cast<float>(std::max(h, 1))};
}

// The commands of the mouse and the keys this frame (not those ImGui takes). Orbit and dolly
// carry their pivot, the surface under the cursor (ViewSession::pivotAt), so that a recording
// replays them.
void pollInput(GLFWwindow* window, float dt, float sceneSize, std::vector<ViewCommand>& out,
               double& lastX, double& lastY, float& scroll, bool& screenshot, bool& togglePanel,
               int& cycleCamera, const std::string& dragMesh, const ViewSession& session,
               OrbitDrag& orbitDrag) {
    const ImGuiIO& io = ImGui::GetIO();
    const Camera& camera = session.camera().camera();
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    const float dx = static_cast<float>(x - lastX), dy = static_cast<float>(y - lastY);
    lastX = x;
    lastY = y;
    auto push = [&](ViewCommandKind kind, float a, float b = 0.0f, float c = 0.0f) {
        ViewCommand cmd;
        cmd.kind = kind;
        cmd.values = {a, b, c};
        out.push_back(cmd);
    };
    auto pushPivoted = [&](ViewCommandKind kind, float a, float b, const glm::vec3& pivot) {
        push(kind, a, b);
        out.back().hasPivot = true;
        out.back().pivot = {pivot.x, pivot.y, pivot.z};
    };
    const glm::vec2 cursor = cursorFraction(window, x, y);
    const bool control = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                         glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    if (!left)
        orbitDrag.active = false;
    if (!io.WantCaptureMouse) {
        if (left && control && !dragMesh.empty() && (dx != 0 || dy != 0)) {
            // Ctrl + left drag: the dynamic mesh moves in the view plane, a thousandth of the
            // scene per pixel.
            const glm::vec3 forward = glm::normalize(camera.target - camera.position);
            const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
            const glm::vec3 up = glm::cross(right, forward);
            const glm::vec3 delta = 1e-3f * sceneSize * (dx * right - dy * up);
            ViewCommand cmd;
            cmd.kind = ViewCommandKind::Drag;
            cmd.key = dragMesh;
            cmd.values = {delta.x, delta.y, delta.z};
            out.push_back(cmd);
        } else if (left && (dx != 0 || dy != 0)) {
            if (!orbitDrag.active) {  // where the drag started
                const glm::vec2 start = cursorFraction(window, x - dx, y - dy);
                orbitDrag = {true, session.pivotAt(start.x, start.y)};
            }
            // Dragging right turns the scene's near side to the right, down lifts the eye.
            pushPivoted(ViewCommandKind::Orbit, -0.3f * dx, 0.3f * dy, orbitDrag.pivot);
        }
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS &&
            (dx != 0 || dy != 0))
            push(ViewCommandKind::Look, -0.2f * dx, -0.2f * dy);
        if (scroll != 0.0f)  // towards the surface under the cursor
            pushPivoted(ViewCommandKind::Dolly, std::pow(0.9f, scroll), 0.0f,
                        session.pivotAt(cursor.x, cursor.y));
    }
    scroll = 0.0f;
    if (io.WantCaptureKeyboard)
        return;
    const float speed = sceneSize * 0.5f * dt *
                        (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 4.0f : 1.0f);
    const auto key = [&](int k) { return glfwGetKey(window, k) == GLFW_PRESS ? 1.0f : 0.0f; };
    const float right = key(GLFW_KEY_D) - key(GLFW_KEY_A), up = key(GLFW_KEY_E) - key(GLFW_KEY_Q),
                forward = key(GLFW_KEY_W) - key(GLFW_KEY_S);
    if (right != 0.0f || up != 0.0f || forward != 0.0f)
        push(ViewCommandKind::Move, right * speed, up * speed, forward * speed);
    // ImGui 1.86 indexes its key state by the GLFW key codes.
    if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) {
        ViewCommand cmd;
        cmd.kind = ViewCommandKind::Reset;
        out.push_back(cmd);
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_C, false))
        ++cycleCamera;
    if (ImGui::IsKeyPressed(GLFW_KEY_F2, false))
        screenshot = true;
    if (ImGui::IsKeyPressed(GLFW_KEY_TAB, false))
        togglePanel = true;
}

float g_scroll = 0.0f;

}  // namespace

void runViewer(const Scene& scene, const ViewerOptions& options) {
    std::vector<ViewCommand> script;
    if (!options.script.empty())
        script = loadViewScript(options.script);
    auto context = openWindow(options);
    GLFWwindow* window = static_cast<GLFWwindow*>(context->nativeWindow());
    glfwSwapInterval(0);  // frame times measure the renderer, not the display's refresh

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 410 core");
    glfwSetScrollCallback(window, [](GLFWwindow* w, double xoff, double yoff) {
        ImGui_ImplGlfw_ScrollCallback(w, xoff, yoff);
        g_scroll += static_cast<float>(yoff);
    });

    struct ImGuiShutdown {
        ~ImGuiShutdown() {
            ImGui_ImplOpenGL3_Shutdown();
            ImGui_ImplGlfw_Shutdown();
            ImGui::DestroyContext();
        }
    } imguiShutdown;

    ViewSessionOptions so = options.session;
    const auto [fbw, fbh] = context->framebufferSize();
    so.render.width = fbw;
    so.render.height = fbh;
    ViewSession session(scene, so);
    PresentStage present;
    ViewerPanel panel;
    Recorder recorder(options.record);
    bool showPanel = options.panel;
    const Bounds3f bounds = scene.bounds();
    const float sceneSize = glm::length(bounds.max - bounds.min);
    double lastX = 0.0, lastY = 0.0;
    glfwGetCursorPos(window, &lastX, &lastY);
    std::size_t next = 0;
    int framesLeft = 0;  // of the script's current `frames N`
    int shotIndex = 0;
    int cameraIndex = options.session.render.camera;
    std::vector<FrameRecord> records;
    std::deque<float> recent;
    OrbitDrag orbitDrag;
    bool quit = false;
    auto frameStart = Clock::now();

    while (!quit && !context->shouldClose()) {
        context->pollEvents();
        std::vector<ViewCommand> commands;
        std::string windowShot;
        bool screenshot = false, togglePanel = false, stillWanted = false;
        // The script: apply its commands up to the next one that needs a frame.
        while (next < script.size() && framesLeft == 0) {
            const ViewCommand& c = script[next];
            if (c.kind == ViewCommandKind::Frames) {
                framesLeft = c.count;
                break;
            }
            if (c.kind == ViewCommandKind::Still) {
                if (session.refining() || !session.lastFrame().rendered) {
                    stillWanted = true;
                    break;
                }
                ++next;
                continue;
            }
            if (c.kind == ViewCommandKind::Screenshot) {
                writeRender(session, c.value);
                ++next;
                continue;
            }
            if (c.kind == ViewCommandKind::WindowShot) {
                windowShot = c.value;
                ++next;
                break;
            }
            if (c.kind == ViewCommandKind::Quit) {
                quit = true;
                break;
            }
            session.apply(c);
            recorder.command(c);
            ++next;
        }
        if (quit)
            break;
        if (framesLeft > 0 && --framesLeft == 0)
            ++next;

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        const bool scripted = next < script.size() || framesLeft > 0 || stillWanted;
        const float dt = std::chrono::duration<float>(Clock::now() - frameStart).count();
        int cycle = 0;
        if (!scripted)
            pollInput(window, std::min(dt, 0.1f), sceneSize, commands, lastX, lastY, g_scroll,
                      screenshot, togglePanel, cycle, panel.dragMesh(session), session, orbitDrag);
        if (cycle > 0 && !scene.cameras.empty()) {
            cameraIndex = (cameraIndex + 1) % static_cast<int>(scene.cameras.size());
            ViewCommand c;
            c.kind = ViewCommandKind::Camera;
            c.count = cameraIndex;
            commands.push_back(c);
        }
        if (togglePanel)
            showPanel = !showPanel;
        const PanelFrameStats stats = panelFrameStats(recent);
        if (showPanel) {
            bool pressed = false;
            const std::vector<ViewCommand> edits = panel.draw(session, stats, pressed);
            commands.insert(commands.end(), edits.begin(), edits.end());
            screenshot = screenshot || pressed;
        }
        for (const ViewCommand& c : commands) {
            try {
                session.apply(c);
                recorder.command(c);
            } catch (const Error& e) {
                spdlog::error("{}", e.what());  // an edit that cannot work is refused, not fatal
            }
        }
        const auto [w, h] = context->framebufferSize();
        if (w > 0 && h > 0)
            session.setFullSize(w, h);
        const ViewFrame& frame = session.renderFrame();

        const GlTexture* left = nullptr;
        const GlTexture* right = nullptr;
        if (session.split()) {
            left = &session.pipeline(VolumeKind::Dense).coneTrace().output();
            right = &session.pipeline(VolumeKind::Octree).coneTrace().output();
        } else {
            left = &session.pipeline(session.volume()).coneTrace().output();
        }
        present.run(*left, right, w, h);
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!windowShot.empty())
            writeWindowShot(windowShot, w, h);
        context->swapBuffers();
        recorder.frame();

        const auto now = Clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - frameStart).count();
        frameStart = now;
        records.push_back({ms, frame.moving, frame.rendered, frame.width, frame.height});
        recent.push_back(static_cast<float>(ms));
        if (recent.size() > 240)
            recent.pop_front();
        if (screenshot) {
            const std::string base = fmt::format("svogi_view_{:03d}", shotIndex++);
            writeRender(session, base + ".exr");
            writeWindowShot(base + ".png", w, h);
        }
        if (options.frames > 0 && static_cast<int>(records.size()) >= options.frames &&
            next >= script.size()) {
            if (!options.screenshot.empty())
                writeRender(session, options.screenshot);
            quit = true;
        }
    }
    recorder.close();
    if (options.session.profile)
        for (const VolumeKind kind : {VolumeKind::Dense, VolumeKind::Octree})
            if (session.hasPipeline(kind))
                std::printf("%s stages (wall ms per run, glFinish-bracketed):\n%s", toString(kind),
                            session.pipeline(kind).timer().toTable().c_str());
    if (!options.stats.empty())
        writeStats(options.stats, records, session);
    const std::uint64_t errors = debugErrorCount();
    SVOGI_CHECK(errors == 0, "{} OpenGL errors in the session; the last: {}", errors,
                lastDebugError());
}

}  // namespace svogi::viewer
