// The GPU voxelizer's voxels as NumPy arrays, and svogi validate, on the process's GL context:
// the same code as the command (tools/validation/gpu_voxels.hpp, voxelizer_validation.hpp), so
// that voxelize()'s count is validate's.
#include "core/error.hpp"
#include "core/output_files.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "core/setting_names.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/device_info.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "python/bindings.hpp"
#include "tools/validation/gpu_voxels.hpp"
#include "tools/validation/voxelizer_validation.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace svogi::python {
namespace {

using tools::GpuVoxels;
using tools::ValidationMode;
using tools::ValidationOptions;

// What voxelize() returns: the grid, the voxels' coordinates and the dense arrays, indexed
// [x, y, z] as the grid's voxel coordinates are.
struct VoxelArrays {
    int resolution = 0;
    std::string mode;
    py::tuple origin;
    double voxelSize = 0.0;
    py::array coordinates;  // int32 K x 3, in ascending linear index
    py::array occupancy;    // bool N x N x N
    py::object albedo;      // float32 N x N x N x 4 (opacity in the last), None in solid mode
    py::object normal;      // float32 N x N x N x 3, None in solid mode
    py::object emission;    // float32 N x N x N x 3, None in solid mode
    py::object report;      // the "gpu" entry of svogi validate's report
};

// A C-ordered array of `shape`, every element zero.
template <typename T>
py::array_t<T> zeros(std::vector<py::ssize_t> shape) {
    py::array_t<T> array(std::move(shape));
    std::fill_n(array.mutable_data(), array.size(), T{});
    return array;
}

// The keyword arguments both functions take, as the command's flags carry them (MiB, seconds).
ValidationOptions validationOptions(int res, const std::string& mode, const std::string& voxelizer,
                                    double memoryBudgetMiB, double cpuMemoryBudgetMiB,
                                    double timeLimitSeconds) {
    ValidationOptions o;
    o.resolution = res;
    o.mode = tools::parseValidationMode(mode);
    o.method = parseVoxelizeMethod(voxelizer, settingName("voxelizer"));
    o.setBudgetsMiB(memoryBudgetMiB, cpuMemoryBudgetMiB);
    o.timeLimitSeconds = timeLimitSeconds;
    o.validate();
    return o;
}

VoxelArrays voxelize(const std::shared_ptr<Scene>& scene, const ValidationOptions& o) {
    SVOGI_CHECK(scene != nullptr, "voxelize: no scene");
    scene->validate();
    const std::shared_ptr<GpuContext> context = sharedContext();
    CpuWorkLimits limits(o.cpuMemoryBudgetBytes, o.timeLimitSeconds);
    limits.setNames(settingName("cpu-memory-budget"), settingName("time-limit"));
    const int n = o.resolution;
    const VoxelGridMap grid = VoxelGridMap::around(scene->bounds(), n);
    const bool surface = o.mode != ValidationMode::Solid;
    // The arrays' budget is checked before the voxelizer runs: a grid too large fails at once.
    limits.requireMemory(fmt::format("the NumPy arrays of the {}^3 grid", n),
                         denseGridBytes(n, surface ? 1.0 + 4.0 * (4 + 3 + 3) : 1.0),
                         surface ? "41 bytes per voxel: occupancy, albedo, normal, emission"
                                 : "1 byte per voxel: occupancy");
    const GpuVoxels gpu =
        tools::voxelizeOnGpu(GpuScene(*scene), grid, o.mode, o.method, o.memoryBudgetBytes, limits);
    limits.requireMemory(fmt::format("the coordinates of {} voxels", gpu.set.size()),
                         std::uint64_t{gpu.set.size()} * 12, "12 bytes per occupied voxel");

    const py::ssize_t side = n;
    auto coordinates = zeros<std::int32_t>({static_cast<py::ssize_t>(gpu.set.size()), 3});
    auto occupancy = zeros<bool>({side, side, side});
    auto xyz = coordinates.mutable_unchecked<2>();
    auto occupied = occupancy.mutable_unchecked<3>();
    for (std::size_t i = 0; i < gpu.set.size(); ++i) {
        const glm::ivec3 v = grid.voxelFromLinearIndex(gpu.set[i]);
        for (int c = 0; c < 3; ++c)
            xyz(i, c) = v[c];
        occupied(v.x, v.y, v.z) = true;
    }
    VoxelArrays out;
    out.albedo = out.normal = out.emission = py::none();
    if (surface) {
        auto albedo = zeros<float>({side, side, side, 4});
        auto normal = zeros<float>({side, side, side, 3});
        auto emission = zeros<float>({side, side, side, 3});
        auto a = albedo.mutable_unchecked<4>();
        auto nr = normal.mutable_unchecked<4>();
        auto e = emission.mutable_unchecked<4>();
        for (const CpuVoxel& v : gpu.voxels) {
            const glm::ivec3 p = v.voxel;
            for (int c = 0; c < 4; ++c)
                a(p.x, p.y, p.z, c) = static_cast<float>(v.albedo[c]);
            for (int c = 0; c < 3; ++c) {
                nr(p.x, p.y, p.z, c) = static_cast<float>(v.normal[c]);
                e(p.x, p.y, p.z, c) = static_cast<float>(v.emission[c]);
            }
        }
        out.albedo = albedo;
        out.normal = normal;
        out.emission = emission;
    }
    out.resolution = n;
    out.mode = tools::toString(o.mode);
    out.origin = py::make_tuple(grid.origin().x, grid.origin().y, grid.origin().z);
    out.voxelSize = grid.voxelSize();
    out.coordinates = coordinates;
    out.occupancy = occupancy;
    out.report = toPython(gpu.report);
    return out;
}

py::dict validate(const std::shared_ptr<Scene>& scene, ValidationOptions o,
                  const std::optional<std::filesystem::path>& images,
                  const std::optional<std::filesystem::path>& report, bool progress) {
    SVOGI_CHECK(scene != nullptr, "validate: no scene");
    o.progress = progress;
    // As the command: the outputs are checked before the work and put in place after it.
    OutputPlan outputs;
    outputs.addInputs(*scene);
    if (report)
        outputs.addOutputFile(settingName("report"), *report);
    if (images)
        outputs.addOutputFolder(settingName("images"), *images);
    outputs.check();
    OutputFiles files;
    if (images) {
        o.imagesDirectory = *images;
        files.createWorkFolder(*images);
    }
    const std::shared_ptr<GpuContext> context = sharedContext();
    tools::ValidationResult result = tools::validateVoxelizer(*scene, o);
    result.report["device"] = toJson(queryDeviceInfo(*context));
    if (report)
        files.write(*report, result.report.dump(2) + "\n");
    files.commit();
    py::dict out;
    out["passed"] = result.passed;
    out["verdict"] = result.verdict;
    out["decided_by"] = result.decidedBy;
    out["summary"] = tools::validationSummary(result);
    out["report"] = toPython(result.report);
    return out;
}

}  // namespace

void bindVoxels(py::module_& m) {
    py::class_<VoxelArrays>(
        m, "Voxels", "The GPU voxelizer's voxels (svogi.voxelize): arrays indexed [x, y, z].")
        .def_readonly("resolution", &VoxelArrays::resolution)
        .def_readonly("mode", &VoxelArrays::mode)
        .def_readonly("origin", &VoxelArrays::origin, "corner of voxel (0, 0, 0), m")
        .def_readonly("voxel_size", &VoxelArrays::voxelSize, "edge of one voxel, m")
        .def_readonly("coordinates", &VoxelArrays::coordinates,
                      "int32 K x 3: each occupied voxel's x, y, z")
        .def_readonly("occupancy", &VoxelArrays::occupancy, "bool N x N x N")
        .def_readonly("albedo", &VoxelArrays::albedo,
                      "float32 N x N x N x 4: mean linear base colour and opacity (None: solid)")
        .def_readonly("normal", &VoxelArrays::normal,
                      "float32 N x N x N x 3: mean unit normal, 0 where opposite normals cancel")
        .def_readonly("emission", &VoxelArrays::emission,
                      "float32 N x N x N x 3: mean emitted radiance")
        .def_readonly("report", &VoxelArrays::report, "svogi validate's 'gpu' entry")
        .def_property_readonly("count", [](const VoxelArrays& v) { return v.coordinates.shape(0); })
        .def("__repr__", [](const VoxelArrays& v) {
            return fmt::format("<svogi.Voxels {}^3 {}: {} voxels>", v.resolution, v.mode,
                               v.coordinates.shape(0));
        });

    const double defaultCpuMiB =
        static_cast<double>(CpuWorkLimits::defaultMemoryBudgetBytes()) / 1048576.0;
    m.def(
        "voxelize",
        [](const std::shared_ptr<Scene>& scene, int res, const std::string& mode,
           const std::string& voxelizer, double memoryBudget, double cpuMemoryBudget,
           double timeLimit) {
            return voxelize(scene, validationOptions(res, mode, voxelizer, memoryBudget,
                                                     cpuMemoryBudget, timeLimit));
        },
        py::arg("scene"), py::arg("res") = 64, py::arg("mode") = "conservative",
        py::arg("voxelizer") = "raster", py::arg("memory_budget") = 2048.0,
        py::arg("cpu_memory_budget") = defaultCpuMiB, py::arg("time_limit") = 600.0,
        "The GPU voxelizer's voxels on svogi validate's grid (the scene's bounds and one voxel "
        "of padding): mode thin, conservative or solid; voxelizer raster or compute; budgets in "
        "MiB.");
    m.def(
        "validate",
        [](const std::shared_ptr<Scene>& scene, int res, const std::string& mode,
           const std::string& voxelizer, double memoryBudget, double cpuMemoryBudget,
           double timeLimit, const std::optional<std::filesystem::path>& images,
           const std::optional<std::filesystem::path>& report, bool progress) {
            return validate(
                scene,
                validationOptions(res, mode, voxelizer, memoryBudget, cpuMemoryBudget, timeLimit),
                images, report, progress);
        },
        py::arg("scene"), py::arg("res") = 64, py::arg("mode") = "conservative",
        py::arg("voxelizer") = "raster", py::arg("memory_budget") = 2048.0,
        py::arg("cpu_memory_budget") = defaultCpuMiB, py::arg("time_limit") = 600.0,
        py::arg("images") = py::none(), py::arg("report") = py::none(), py::arg("progress") = false,
        "svogi validate: the GPU voxelizer against CGAL, OpenVDB and the 6-separating set. "
        "Returns {passed, verdict, decided_by, summary, report}; images: a folder for the slice "
        "PNGs; report: a JSON file to write.");
}

}  // namespace svogi::python
