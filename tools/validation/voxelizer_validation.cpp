#include "tools/validation/voxelizer_validation.hpp"

#include "core/compare/voxel_set_analysis.hpp"
#include "core/compare/voxel_set_metrics.hpp"
#include "core/compare/voxel_slice_images.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "core/scene/triangle_census.hpp"
#include "core/setting_names.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "validation/cgal_reference.hpp"
#include "validation/openvdb_reference.hpp"
#include "validation/surface_attribute_reference.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>

namespace svogi::tools {

namespace {

using Indices = std::vector<std::uint64_t>;

// A solid-mode difference is a tie when the voxel's centre is this close to the surface: the
// rasterizer snaps vertices to 1/2^8 pixel, which moves a projected edge by up to 1/512 voxel.
constexpr double kSolidTieVoxels = 0.01;

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Indices intersection(const Indices& a, const Indices& b) {
    Indices out;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

Indices difference(const Indices& a, const Indices& b) {
    Indices out;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

bool isSubset(const Indices& small, const Indices& large) {
    return std::includes(large.begin(), large.end(), small.begin(), small.end());
}

// JSON has no infinity: an unbounded distance (one set empty) is null.
nlohmann::json finiteOrNull(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// Mean, 95th percentile and maximum of a sample (nulls when it is empty).
nlohmann::json distribution(std::vector<double> values) {
    if (values.empty())
        return {{"count", 0}, {"mean", nullptr}, {"p95", nullptr}, {"max", nullptr}};
    std::sort(values.begin(), values.end());
    double sum = 0.0;
    for (const double v : values)
        sum += v;
    const std::size_t p95 = std::min(
        values.size() - 1,
        static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(values.size()))) - 1);
    return {{"count", values.size()},
            {"mean", sum / static_cast<double>(values.size())},
            {"p95", values[p95]},
            {"max", values.back()}};
}

// The GPU's set against one reference: overlap scores and both directed Hausdorff distances.
nlohmann::json comparison(const Indices& gpu, const Indices& reference, int n, double seconds,
                          const CpuWorkLimits& limits) {
    const VoxelSetMetrics m = compareVoxelSets(gpu, reference);
    return {{"reference_voxels", m.referenceCount},
            {"reference_seconds", seconds},
            {"common", m.common},
            {"extra", m.extra.size()},
            {"missed", m.missed.size()},
            {"precision", m.precision},
            {"recall", m.recall},
            {"iou", m.iou},
            {"dice", m.dice},
            {"hausdorff_gpu_to_reference_voxels",
             finiteOrNull(directedHausdorffVoxels(gpu, reference, n, limits))},
            {"hausdorff_reference_to_gpu_voxels",
             finiteOrNull(directedHausdorffVoxels(reference, gpu, n, limits))}};
}

// Colour and normal of the voxels both sets share, against the closest surface point.
nlohmann::json attributeErrors(const Scene& scene, const VoxelGridMap& grid, const GpuVoxels& gpu,
                               const Indices& shared, bool progress, const CpuWorkLimits& limits) {
    ProgressReporter reporter("closest surface points", progress);
    const std::vector<SurfaceAttributes> reference =
        closestSurfaceAttributes(scene, grid, shared, reporter.callback(), limits);
    const double seconds = reporter.finish();
    std::vector<double> albedoError, normalError, distance;
    std::size_t cancelledNormals = 0;
    std::size_t at = 0;  // walks gpu.set, which is sorted like `shared`
    for (std::size_t i = 0; i < shared.size(); ++i) {
        while (gpu.set[at] < shared[i])
            ++at;
        const CpuVoxel& v = gpu.voxels[at];
        const SurfaceAttributes& r = reference[i];
        double worst = 0.0;
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(v.albedo[c] - static_cast<double>(r.albedo[c])));
        albedoError.push_back(worst);
        distance.push_back(r.distanceVoxels);
        if (glm::length(v.normal) == 0.0) {
            ++cancelledNormals;  // opposite normals averaged to zero: no direction to compare
            continue;
        }
        const double cosine = std::clamp(glm::dot(v.normal, glm::dvec3(r.normal)), -1.0, 1.0);
        normalError.push_back(std::acos(cosine) * 180.0 / std::numbers::pi);
    }
    return {{"voxels", shared.size()},
            {"reference_seconds", seconds},
            {"albedo_abs_error", distribution(albedoError)},
            {"normal_error_degrees", distribution(normalError)},
            {"cancelled_normals", cancelledNormals},
            {"surface_distance_voxels", distribution(distance)}};
}

nlohmann::json leakReport(const Indices& walls, const Indices& inside, int n,
                          const CpuWorkLimits& limits) {
    const LeakTestResult six = leakTest(walls, inside, n, VoxelConnectivity::Six, limits);
    const LeakTestResult all = leakTest(walls, inside, n, VoxelConnectivity::TwentySix, limits);
    return {{"available", true},
            {"inside_voxels", six.insideVoxels},
            {"six_connected", {{"reached", six.reached}, {"leaks", six.leaks()}}},
            {"twenty_six_connected", {{"reached", all.reached}, {"leaks", all.leaks()}}}};
}

}  // namespace

void ValidationOptions::setBudgetsMiB(double gpuMiB, double cpuMiB) {
    // The upper bounds keep the conversion to bytes defined.
    const std::string gpu = settingName("memory-budget", fmt::format("{}", gpuMiB));
    SVOGI_CHECK(gpuMiB > 0.0, "{} MiB is not positive", gpu);
    SVOGI_CHECK(gpuMiB <= 1048576.0, "{} MiB is over 1048576 MiB", gpu);
    memoryBudgetBytes = static_cast<std::size_t>(gpuMiB * 1048576.0);
    SVOGI_CHECK(cpuMiB >= 1.0 && cpuMiB <= 1048576.0, "{} MiB is outside [1, 1048576]",
                settingName("cpu-memory-budget", fmt::format("{}", cpuMiB)));
    cpuMemoryBudgetBytes = static_cast<std::uint64_t>(cpuMiB * 1048576.0);
}

void ValidationOptions::validate() const {
    // 2 is a power of two too, but the grid keeps a voxel of padding on each side
    // (VoxelGridMap::around), which leaves none inside.
    SVOGI_CHECK(resolution >= 4 && resolution <= 1024 &&
                    std::has_single_bit(static_cast<unsigned>(resolution)),
                "{}: the resolution must be a power of two from 4 to 1024",
                settingName("res", std::to_string(resolution)));
    SVOGI_CHECK(memoryBudgetBytes > 0, "the memory budget is zero");
    SVOGI_CHECK(cpuMemoryBudgetBytes > 0, "{}: the CPU memory budget is zero",
                settingName("cpu-memory-budget"));
    SVOGI_CHECK(std::isfinite(timeLimitSeconds) && timeLimitSeconds >= 0.0,
                "{}: not a number of seconds >= 0 (0: no limit)",
                settingName("time-limit", fmt::format("{}", timeLimitSeconds)));
}

ValidationResult validateVoxelizer(const Scene& scene, const ValidationOptions& o) {
    o.validate();
    scene.validate();
    CpuWorkLimits limits(o.cpuMemoryBudgetBytes, o.timeLimitSeconds);
    limits.setNames(settingName("cpu-memory-budget"), settingName("time-limit"));
    const int n = o.resolution;
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);
    nlohmann::json report = {
        {"scene", scene.name},
        {"source", scene.source.string()},
        {"triangles", scene.triangleCount()},
        {"resolution", n},
        {"mode", toString(o.mode)},
        {"grid",
         {{"origin", {grid.origin().x, grid.origin().y, grid.origin().z}},
          {"voxel_size", grid.voxelSize()}}},
        {"limits",
         {{"cpu_memory_budget_mib", static_cast<double>(o.cpuMemoryBudgetBytes) / 1048576.0},
          {"time_limit_seconds", o.timeLimitSeconds}}}};

    // The set references see each distinct triangle once (core/scene/triangle_census.hpp): the same
    // sets, without the work of a file that repeats its triangles.
    constexpr std::uint64_t kCensusBytesPerTriangle = 64;  // key, order, flags, kept indices
    limits.requireMemory(
        fmt::format("the triangle census of {} triangles", scene.triangleCount()),
        scene.triangleCount() * kCensusBytesPerTriangle + scene.vertexCount() * sizeof(glm::vec3),
        fmt::format("{} bytes per triangle and a copy of the positions", kCensusBytesPerTriangle));
    const UniqueTriangles unique = withoutRepeatedTriangles(scene);
    const Scene& setScene = unique.scene;
    report["triangle_census"] = unique.census.toJson();

    // The solid set serves solid mode as its reference and the surface modes' leak test. An
    // open mesh has none: an error for solid mode, a note for the others.
    std::optional<Indices> solid;
    double solidSeconds = 0.0;
    {
        ProgressReporter reporter("CGAL solid set", o.progress);
        try {
            SolidSetNotes notes;
            solid = sortedLinearIndices(grid, cgalSolidVoxels(scene, grid, &solidSeconds,
                                                              reporter.callback(), &notes, limits));
            // The GPU's parity fill depends on neither orientation nor shared vertices; the
            // reference needed both.
            report["reoriented_meshes"] = notes.reorientedMeshes;
            report["welded_meshes"] = nlohmann::json::array();
            for (const SolidSetNotes::Weld& w : notes.weldedMeshes)
                report["welded_meshes"].push_back(
                    {{"mesh", w.mesh}, {"vertices", w.vertices}, {"positions", w.positions}});
        } catch (const CpuLimitError&) {
            throw;  // over a limit: not a missing reference
        } catch (const Error& e) {
            SVOGI_CHECK(o.mode != ValidationMode::Solid, "{}: {}", settingName("mode", "solid"),
                        e.what());
            report["leak_test"] = {{"available", false}, {"reason", e.what()}};
        }
        reporter.finish();
    }

    limits.checkTime("the CGAL solid set");
    const GpuScene gpuScene(scene);
    const GpuVoxels gpu =
        voxelizeOnGpu(gpuScene, grid, o.mode, o.method, o.memoryBudgetBytes, limits);
    report["gpu"] = gpu.report;

    ValidationResult result;
    Indices primary;          // the reference the verdict and the images use
    std::string primaryName;  // its key in report["references"]
    if (o.mode == ValidationMode::Solid) {
        primary = *solid;
        primaryName = "cgal_solid";
        report["references"][primaryName] = comparison(gpu.set, primary, n, solidSeconds, limits);
        // Each difference is judged by its centre's distance to the surface.
        Indices differing;
        std::set_symmetric_difference(gpu.set.begin(), gpu.set.end(), primary.begin(),
                                      primary.end(), std::back_inserter(differing));
        std::size_t farFromSurface = 0;
        double farthest = 0.0;
        if (!differing.empty()) {
            for (const SurfaceAttributes& a :
                 closestSurfaceAttributes(scene, grid, differing, {}, limits)) {
                farthest = std::max(farthest, a.distanceVoxels);
                farFromSurface += a.distanceVoxels > kSolidTieVoxels ? 1 : 0;
            }
        }
        report["ties"] = {{"rule", fmt::format("a differing voxel is a tie when its centre lies "
                                               "within {} voxel of the surface",
                                               kSolidTieVoxels)},
                          {"differing", differing.size()},
                          {"outside_ties", farFromSurface},
                          {"largest_centre_distance_voxels", farthest}};
        result.passed = farFromSurface == 0;
        result.verdict = fmt::format(
            "solid: every voxel that differs from CGAL's solid set has its centre within {} voxel "
            "of the surface ({} of {} differing voxels do not)",
            kSolidTieVoxels, farFromSurface, differing.size());
        result.decidedBy =
            "the 'differing voxels' line; the 'vs cgal_solid' counts include those ties";
    } else {
        double cSeconds = 0.0;
        Indices c;
        {
            ProgressReporter reporter("CGAL conservative set", o.progress);
            c = sortedLinearIndices(grid, cgalConservativeVoxels(setScene, grid, &cSeconds,
                                                                 reporter.callback(), limits));
            reporter.finish();
        }
        report["references"]["cgal_conservative"] = comparison(gpu.set, c, n, cSeconds, limits);
        if (o.mode == ValidationMode::Thin) {
            const auto start = std::chrono::steady_clock::now();
            const Indices six = sixSeparatingVoxelSet(setScene, grid, true, 0.0, limits);
            report["references"]["six_separating"] =
                comparison(gpu.set, six, n, secondsSince(start), limits);
            if (o.method == VoxelizeMethod::Compute) {
                // The compute voxelizer runs the 6-separating test itself: equal to the set
                // outside the voxels its float arithmetic may decide either way.
                const Indices band =
                    sixSeparatingTieBand(setScene, grid, kConservativeTieBracket, limits);
                const std::size_t extra = difference(difference(gpu.set, six), band).size();
                const std::size_t missed = difference(difference(six, gpu.set), band).size();
                const std::size_t extraC =
                    difference(difference(gpu.set, c),
                               conservativeTieBand(setScene, grid, kConservativeTieBracket, limits))
                        .size();
                report["ties"] = {{"bracket_voxels", kConservativeTieBracket},
                                  {"band_voxels", band.size()},
                                  {"extra_outside_band", extra},
                                  {"missed_outside_band", missed},
                                  {"extra_outside_c_band", extraC}};
                result.passed = extra == 0 && missed == 0 && extraC == 0;
                result.verdict = fmt::format(
                    "thin (compute): equal to the 6-separating set outside its {}-voxel tie band "
                    "({} extra, {} missed outside it), and inside C ({} extra)",
                    kConservativeTieBracket, extra, missed, extraC);
                result.decidedBy = "the 'tie band' line and C's extra voxels outside its band";
            } else {
                // Extras are allowed only within the rasterizer's snapping distance of either
                // reference (kThinSnapTolerance): the relaxed 6-separating set, C's tie band.
                const Indices sixRelaxed =
                    sixSeparatingVoxelSet(setScene, grid, true, kThinSnapTolerance, limits);
                const Indices cBand =
                    conservativeTieBand(setScene, grid, kThinSnapTolerance, limits);
                const std::size_t extraC = difference(difference(gpu.set, c), cBand).size();
                const std::size_t extraSix = difference(gpu.set, sixRelaxed).size();
                report["ties"] = {{"snap_tolerance_voxels", kThinSnapTolerance},
                                  {"extra_outside_six_separating_band", extraSix},
                                  {"extra_outside_c_band", extraC}};
                result.passed = extraC == 0 && extraSix == 0;
                result.verdict = fmt::format(
                    "thin: no voxel outside the 6-separating set or C, beyond the rasterizer's "
                    "snapping distance of {:.4f} voxel ({} and {} extra)",
                    kThinSnapTolerance, extraSix, extraC);
                result.decidedBy =
                    "the 'beyond the snapping distance' line; thin mode may miss voxels, so "
                    "recall and the missed counts of the 'vs' lines are reported, not judged";
            }
            primary = six;
            primaryName = "six_separating";
            if (solid)
                report["leak_test_six_separating_reference"] = leakReport(six, *solid, n, limits);
        } else {
            const auto start = std::chrono::steady_clock::now();
            const Indices band =
                conservativeTieBand(setScene, grid, kConservativeTieBracket, limits);
            const double bandSeconds = secondsSince(start);
            const std::size_t extra = difference(difference(gpu.set, c), band).size();
            const std::size_t missed = difference(difference(c, gpu.set), band).size();
            report["ties"] = {{"bracket_voxels", kConservativeTieBracket},
                              {"band_voxels", band.size()},
                              {"band_seconds", bandSeconds},
                              {"extra_outside_band", extra},
                              {"missed_outside_band", missed}};
            result.passed = extra == 0 && missed == 0;
            result.verdict = fmt::format(
                "conservative: equal to CGAL's C outside the {}-voxel tie band ({} extra, {} "
                "missed outside it)",
                kConservativeTieBracket, extra, missed);
            result.decidedBy =
                "the 'tie band' line; the OpenVDB bracket is a float cross-check of C, reported "
                "and not judged: voxels that only touch the surface (a face on a voxel plane, a "
                "corner) lie exactly on its bounds h/2 and sqrt(3)/2 h, where a float distance "
                "falls either side";
            primary = c;
            primaryName = "cgal_conservative";
            ProgressReporter reporter("OpenVDB distance bracket", o.progress);
            const VdbBracket vdb = openvdbBracket(setScene, grid, limits);
            reporter.finish();
            const Indices inner = sortedLinearIndices(grid, vdb.inner),
                          outer = sortedLinearIndices(grid, vdb.outer);
            const Indices refined = sortedLinearIndices(grid, vdb.refined);
            report["openvdb"] = {
                {"inner_voxels", inner.size()},       {"outer_voxels", outer.size()},
                {"inner_in_c", isSubset(inner, c)},   {"c_in_outer", isSubset(c, outer)},
                {"refined_equals_c", refined == c},   {"field_seconds", vdb.fieldSeconds},
                {"refine_seconds", vdb.refineSeconds}};
        }
        if (solid)
            report["leak_test"] = leakReport(gpu.set, *solid, n, limits);
        report["attributes"] =
            attributeErrors(scene, grid, gpu, intersection(gpu.set, primary), o.progress, limits);
    }
    report["primary_reference"] = primaryName;

    if (!o.imagesDirectory.empty()) {
        const VoxelSliceImages images =
            writeVoxelSliceImages(o.imagesDirectory, n, intersection(gpu.set, primary),
                                  difference(gpu.set, primary), difference(primary, gpu.set));
        nlohmann::json slices = nlohmann::json::array();
        for (const auto& p : images.slices)
            slices.push_back(p.string());
        report["images"] = {
            {"against", primaryName}, {"overview", images.overview.string()}, {"slices", slices}};
    }
    report["verdict"] = {
        {"passed", result.passed}, {"rule", result.verdict}, {"decided_by", result.decidedBy}};
    report["limits"]["seconds"] = limits.elapsedSeconds();
    result.report = std::move(report);
    return result;
}

std::string validationSummary(const ValidationResult& result) {
    const nlohmann::json& r = result.report;
    // Null is an unbounded distance (an empty set) or the statistic of an empty sample.
    auto number = [](const nlohmann::json& v, const char* format = "{:.2f}",
                     const char* null = "inf") {
        return v.is_null() ? std::string(null) : fmt::format(fmt::runtime(format), v.get<double>());
    };
    std::string out = fmt::format("validate {} ({} triangles) at {}^3, mode {}\n",
                                  r["scene"].get<std::string>(), r["triangles"].get<std::size_t>(),
                                  r["resolution"].get<int>(), r["mode"].get<std::string>());
    const nlohmann::json& gpu = r["gpu"];
    out += fmt::format("  GPU {} ({}): {} voxels in {:.3f} s", gpu["stage"].get<std::string>(),
                       gpu.value("voxelizer", std::string("raster")),
                       gpu["voxels"].get<std::size_t>(), gpu["wall_seconds"].get<double>());
    if (gpu.contains("fragments"))
        out += fmt::format(" ({} fragments, {} pass{})", gpu["fragments"].get<std::size_t>(),
                           gpu["passes"].get<int>(), gpu["passes"].get<int>() == 1 ? "" : "es");
    out += "\n";
    if (r.contains("triangle_census")) {
        const nlohmann::json& t = r["triangle_census"];
        const auto count = [&](const char* key) { return t[key].get<std::uint64_t>(); };
        if (count("degenerate") > 0 || count("duplicates") > 0)
            out += fmt::format(
                "  triangles: {} degenerate ({} with a repeated index, {} coincident, {} "
                "collinear: they mark their points and edges), {} repeating an earlier one (left "
                "out of the set references, which they do not change)\n",
                count("degenerate"), count("repeated_index"), count("coincident"),
                count("collinear"), count("duplicates"));
    }
    if (r.contains("welded_meshes"))
        for (const auto& w : r["welded_meshes"])
            out += fmt::format(
                "  mesh '{}': welded {} -> {} positions for CGAL's solid set (vertices at "
                "bit-equal positions are one corner there)\n",
                w["mesh"].get<std::string>(), w["vertices"].get<std::size_t>(),
                w["positions"].get<std::size_t>());
    if (r.contains("reoriented_meshes"))
        for (const auto& name : r["reoriented_meshes"])
            out += fmt::format(
                "  mesh '{}': faces inconsistently oriented; re-oriented for CGAL's solid set "
                "(closed and manifold once oriented)\n",
                name.get<std::string>());
    for (const auto& [name, c] : r["references"].items())
        out += fmt::format(
            "  vs {:<17} {:>9} voxels ({:.2f} s): extra {}, missed {}, precision {:.4f}, recall "
            "{:.4f}, IoU {:.4f}, Dice {:.4f}, Hausdorff GPU->ref {} ref->GPU {} voxels\n",
            name, c["reference_voxels"].get<std::size_t>(), c["reference_seconds"].get<double>(),
            c["extra"].get<std::size_t>(), c["missed"].get<std::size_t>(),
            c["precision"].get<double>(), c["recall"].get<double>(), c["iou"].get<double>(),
            c["dice"].get<double>(), number(c["hausdorff_gpu_to_reference_voxels"]),
            number(c["hausdorff_reference_to_gpu_voxels"]));
    if (r.contains("ties")) {
        const nlohmann::json& t = r["ties"];
        if (t.contains("snap_tolerance_voxels"))
            out += fmt::format(
                "  beyond the snapping distance ({:.4f} voxel): extra against the 6-separating "
                "set {}, against C {}\n",
                t["snap_tolerance_voxels"].get<double>(),
                t["extra_outside_six_separating_band"].get<std::size_t>(),
                t["extra_outside_c_band"].get<std::size_t>());
        else if (t.contains("band_voxels"))
            out +=
                fmt::format("  tie band ({} voxel): {} voxels; outside it: extra {}, missed {}\n",
                            t["bracket_voxels"].get<double>(), t["band_voxels"].get<std::size_t>(),
                            t["extra_outside_band"].get<std::size_t>(),
                            t["missed_outside_band"].get<std::size_t>());
        else
            out += fmt::format(
                "  differing voxels {}: centre farther than the tie distance from the surface: {} "
                "(largest {:.4f} voxel)\n",
                t["differing"].get<std::size_t>(), t["outside_ties"].get<std::size_t>(),
                t["largest_centre_distance_voxels"].get<double>());
    }
    if (r.contains("openvdb")) {
        const nlohmann::json& v = r["openvdb"];
        auto yes = [](const nlohmann::json& b) { return b.get<bool>() ? "yes" : "NO"; };
        out += fmt::format(
            "  OpenVDB bracket ({:.2f} s): {{d <= h/2}} ({}) in C: {}; C in {{d <= sqrt(3)/2 h}} "
            "({}): {}; refined band = C: {}\n",
            v["field_seconds"].get<double>() + v["refine_seconds"].get<double>(),
            v["inner_voxels"].get<std::size_t>(), yes(v["inner_in_c"]),
            v["outer_voxels"].get<std::size_t>(), yes(v["c_in_outer"]), yes(v["refined_equals_c"]));
    }
    auto leakLine = [&](const char* key, const char* what) {
        if (!r.contains(key))
            return;
        const nlohmann::json& l = r[key];
        if (!l["available"].get<bool>()) {
            out += fmt::format("  leak test: not available: {}\n", l["reason"].get<std::string>());
            return;
        }
        out += fmt::format(
            "  leak test{} ({} inside voxels): a 6-connected flood from outside reaches {}, a "
            "26-connected one {}\n",
            what, l["inside_voxels"].get<std::size_t>(),
            l["six_connected"]["reached"].get<std::size_t>(),
            l["twenty_six_connected"]["reached"].get<std::size_t>());
    };
    leakLine("leak_test", "");
    leakLine("leak_test_six_separating_reference", " of the 6-separating reference");
    if (r.contains("attributes")) {
        const nlohmann::json& a = r["attributes"];
        const nlohmann::json& c = a["albedo_abs_error"];
        const nlohmann::json& nrm = a["normal_error_degrees"];
        out += fmt::format(
            "  attributes on {} shared voxels vs the closest surface point: albedo error mean {} "
            "p95 {} max {}; normal error mean {} p95 {} max {} degrees\n",
            a["voxels"].get<std::size_t>(), number(c["mean"], "{:.4f}", "-"),
            number(c["p95"], "{:.4f}", "-"), number(c["max"], "{:.4f}", "-"),
            number(nrm["mean"], "{:.1f}", "-"), number(nrm["p95"], "{:.1f}", "-"),
            number(nrm["max"], "{:.1f}", "-"));
    }
    if (r.contains("images"))
        out += fmt::format("  images: {} ({} slices)\n", r["images"]["overview"].get<std::string>(),
                           r["images"]["slices"].size());
    out += fmt::format("verdict: {} ({})\n", result.passed ? "PASS" : "FAIL", result.verdict);
    if (!result.decidedBy.empty())
        out += fmt::format("  decided by {}\n", result.decidedBy);
    return out;
}

}  // namespace svogi::tools
