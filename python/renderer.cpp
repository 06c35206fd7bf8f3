// A Renderer: one RenderPipeline over either volume, with the settings of svogi render given
// as keyword arguments (the settings table, gpu/frame/render_settings.hpp), on the process's
// one headless GL context.
#include "core/error.hpp"
#include "core/io/image_channels.hpp"
#include "core/output_files.hpp"
#include "core/scene/scene.hpp"
#include "gpu/frame/frame_aovs.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/frame/render_settings.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/debug_output.hpp"
#include "gpu/platform/device_info.hpp"
#include "gpu/platform/shader_program.hpp"
#include "python/bindings.hpp"
#include "python/glm_casters.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace svogi::python {
namespace {

// The process's one GL context: made at the first need, shared by every Renderer (each holds a
// reference, so that none outlives it), and given up by the module at interpreter exit; it is
// destroyed when the last Renderer that holds it is.
std::shared_ptr<GpuContext>& contextSlot() {
    static std::shared_ptr<GpuContext> context;
    return context;
}

}  // namespace

std::shared_ptr<GpuContext> sharedContext() {
    std::shared_ptr<GpuContext>& slot = contextSlot();
    if (!slot)
        slot = std::shared_ptr<GpuContext>(createHeadlessContext());
    slot->makeCurrent();
    return slot;
}

namespace {

// A keyword's value as a setting's words: True/False -> on/off, numbers as Python writes them.
std::string settingValue(const std::string& key, const py::handle& value) {
    if (py::isinstance<py::bool_>(value))
        return value.cast<bool>() ? "on" : "off";
    if (py::isinstance<py::str>(value) || py::isinstance<py::int_>(value) ||
        py::isinstance<py::float_>(value))
        return py::str(value).cast<std::string>();
    throw Error(fmt::format("{}: expected a string, a number or a bool, got a {}", key,
                            py::str(value.get_type().attr("__name__")).cast<std::string>()));
}

RenderOptions optionsFrom(const py::kwargs& settings) {
    RenderOptions options;
    for (const auto& [name, value] : settings) {
        const std::string key = settingKeyOf(py::str(name).cast<std::string>());
        if (key == "size") {
            const auto [w, h] = value.cast<std::pair<int, int>>();
            options.width = w;
            options.height = h;
        } else if (key == "width" || key == "height" || key == "camera") {
            (key == "width"    ? options.width
             : key == "height" ? options.height
                               : options.camera) = value.cast<int>();
        } else if (key == "memory-budget-mib") {
            const double mib = value.cast<double>();
            SVOGI_CHECK(mib >= 0.0 && mib <= double(1ull << 40),
                        "memory_budget_mib={}: expected 0 to 2^40 MiB", mib);
            options.memoryBudgetBytes = static_cast<std::size_t>(mib * 1048576.0);
        } else if (key == "isotropic") {
            options.mip.anisotropic = !value.cast<bool>();
        } else if (const RenderSetting* setting = findRenderSetting(key)) {
            applyRenderSetting(options, *setting, settingValue(key, value));
        } else {
            std::string known = "size, width, height, camera, memory_budget_mib, isotropic";
            for (const RenderSetting& s : renderSettings())
                known += ", " + keywordOf(s.key);
            throw Error(fmt::format("{}: not a setting (expected one of {})",
                                    py::str(name).cast<std::string>(), known));
        }
    }
    options.validate();
    return options;
}

class Renderer {
  public:
    Renderer(std::shared_ptr<Scene> scene, const py::kwargs& settings)
        : m_options(optionsFrom(settings)), m_context(sharedContext()) {
        SVOGI_CHECK(scene != nullptr, "Renderer: no scene");
        m_scene = std::move(scene);
        m_pipeline = std::make_unique<RenderPipeline>(m_scene, m_options);
    }

    py::array_t<float> render(int frames) {
        SVOGI_CHECK(frames >= 1 && frames <= 100000, "frames={}: expected 1 to 100000", frames);
        m_context->makeCurrent();
        for (int f = 0; f < frames; ++f)
            m_pipeline->renderFrame();
        m_image = m_pipeline->readImage();
        SVOGI_CHECK(m_image.isFinite(), "the rendered image has NaN or infinite pixels");
        return toArray(m_image, 3);
    }
    py::array_t<float> image(bool alpha) const {
        SVOGI_CHECK(!m_image.isEmpty(), "no frame yet: call render() first");
        return toArray(m_image, alpha ? 4 : 3);
    }
    py::object report() {
        m_context->makeCurrent();
        return toPython(m_pipeline->report());
    }
    py::dict stageTimes() const {
        py::dict times;
        for (const nlohmann::json& row : m_pipeline->timer().toJson())
            times[py::str(row["stage"].get<std::string>())] = toPython(row);
        return times;
    }
    py::list stagePlan() const {
        py::list plan;
        for (const StageDecision& d : m_pipeline->stagePlan()) {
            py::dict row;
            row["stage"] = d.stage;
            row["ran"] = d.ran;
            row["why"] = d.ran ? d.detail : describe(d.reason);
            plan.append(row);
        }
        return plan;
    }
    py::dict aovs() {
        m_context->makeCurrent();
        return channelsToDict(renderAovs(*m_pipeline));
    }
    void writeAovs(const std::filesystem::path& path) {
        SVOGI_CHECK(path.extension() == ".exr",
                    "{}: expected a .exr file (the layers are channels of one EXR)", path.string());
        m_context->makeCurrent();
        OutputFiles files;
        files.write(path, encodeExrChannels(path, renderAovs(*m_pipeline)));
        files.commit();
    }
    void setCamera(const glm::vec3& position, const glm::vec3& target, const glm::vec3& up,
                   float yfov) {
        Camera camera;
        camera.name = "python";
        camera.position = position;
        camera.target = target;
        camera.up = up;
        camera.yfov = yfov;
        m_pipeline->setCamera(camera);
    }
    void materialsChanged() {
        m_context->makeCurrent();
        m_pipeline->markMaterialsChanged();
    }
    void lightsChanged() { m_pipeline->markLightsChanged(); }
    void geometryChanged() { m_pipeline->markGeometryChanged(); }
    std::shared_ptr<Scene> scene() const { return m_scene; }
    py::object options() const { return toPython(m_options.toJson()); }

  private:
    RenderOptions m_options;
    std::shared_ptr<GpuContext> m_context;  // before the pipeline: outlives it
    std::shared_ptr<Scene> m_scene;
    std::unique_ptr<RenderPipeline> m_pipeline;
    Image m_image;
};

}  // namespace

void bindRenderer(py::module_& m) {
    py::class_<Renderer>(m, "Renderer", R"(A frame renderer over the octree or the dense volume.

Renderer(scene, **settings): the settings are svogi render's flags as keywords, with '_' for
'-' (volume="dense", res=64, mode="indirect", cones=16, step_factor=0.25,
interleaved_cones=False, isotropic=True, size=(256, 256), camera=0, memory_budget_mib=512).
The renderer shares `scene`: after editing its materials, lights or meshes, call
materials_changed(), lights_changed() or geometry_changed().)")
        .def(py::init<std::shared_ptr<Scene>, const py::kwargs&>(), py::arg("scene"))
        .def("render", &Renderer::render, py::arg("frames") = 1,
             "Renders `frames` frames; the last as float32 H x W x 3, linear, top row first.")
        .def("image", &Renderer::image, py::arg("alpha") = false, "The last frame again.")
        .def("report", &Renderer::report,
             "What svogi render --report writes: options, scene, stage plan, times, memory.")
        .def("stage_times", &Renderer::stageTimes,
             "{stage: {gpu_ms, cpu_ms, samples, ...}} over the frames so far.")
        .def("stage_plan", &Renderer::stagePlan,
             "The last frame's stages: [{stage, ran, why}], why a skipped stage did not run.")
        .def("aovs", &Renderer::aovs,
             "The last frame's layers as {channel: float32 H x W}: R G B A, direct.*, "
             "indirect.*, specular.*, ao.Y, albedo.*, emission.*, N.X N.Y N.Z, Z "
             "(svogi render --aovs).")
        .def("write_aovs", &Renderer::writeAovs, py::arg("path"),
             "The layers as one multi-channel EXR, as svogi render --aovs writes it.")
        .def("set_camera", &Renderer::setCamera, py::arg("position"), py::arg("target"),
             py::arg("up") = glm::vec3(0.0f, 1.0f, 0.0f), py::arg("yfov") = 0.8f)
        .def("materials_changed", &Renderer::materialsChanged)
        .def("lights_changed", &Renderer::lightsChanged)
        .def("geometry_changed", &Renderer::geometryChanged)
        .def_property_readonly("scene", &Renderer::scene)
        .def_property_readonly("options", &Renderer::options);

    m.def(
        "settings",
        [] {
            py::list rows;
            for (const RenderSetting& s : renderSettings()) {
                py::dict row;
                row["key"] = keywordOf(s.key);
                row["help"] = std::string(s.help);
                py::list words;
                for (std::string_view w : s.words)
                    words.append(std::string(w));
                row["words"] = words;
                rows.append(row);
            }
            return rows;
        },
        "The Renderer's settings: [{key, help, words}].");
    m.def(
        "device",
        [] {
            const std::shared_ptr<GpuContext> context = sharedContext();
            return toPython(toJson(queryDeviceInfo(*context)));
        },
        "The OpenGL device, as svogi info reports it.");
    m.def(
        "shader_directory", [] { return shaderDirectory().string(); },
        "The folder the shaders are read from.");
    m.def(
        "problems",
        [] {
            const UniformProblemStats uniforms = uniformProblemStats();
            py::dict d;
            d["gl_errors"] = debugErrorCount();
            d["last_gl_error"] = lastDebugError();
            d["uniform_problems"] = uniforms.problems;
            d["last_uniform_problem"] = uniforms.last;
            return d;
        },
        "GL debug-output errors and (with SVOGI_UNIFORM_CHECKS=1 at import, as for svogi) "
        "uniform problems so far in this process: what fails a test.");
    const char* checks = std::getenv("SVOGI_UNIFORM_CHECKS");
    enableUniformChecks(checks != nullptr && std::string(checks) == "1");
    // Given up at interpreter exit; the last Renderer alive then destroys it.
    py::module_::import("atexit").attr("register")(py::cpp_function([] { contextSlot().reset(); }));
}

}  // namespace svogi::python
