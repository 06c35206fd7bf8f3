#pragma once
// svogi bench scale: one scene over a run of resolutions (64^3 up to where the volumes stop),
// the octree beside the dense volume. Its cells are a bench matrix's (tools/bench_matrix.hpp) and
// their records the matrix's (cell_*.json, so that `bench summarize` and tools/error_vs_time.py
// read them); what the sweep adds is scale.json: for every resolution the dense volume's own
// textures as computed (never allocated, so also where it cannot run), and every cell that a
// volume refused (the octree's voxels per side, the memory budget) with the refusal, since where
// a volume stops is one of the curve's results. tools/scale_curve.py draws the curve.

#include "tools/bench_matrix.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace svogi::tools {

/// The schema of scale.json (docs/schemas/bench_scale.schema.json).
inline constexpr const char* kScaleSchema = "svogi-bench-scale/1";

/// How one cell of the sweep ended: its record's file name, or the refusal's message.
struct ScaleOutcome {
    BenchCell cell;
    std::string record;   ///< "cell_0003.json"; empty when refused
    std::string refusal;  ///< svogi::Error's message; empty when it ran
};

/// scale.json over the outcomes, in resolution order: per resolution its cells and the dense
/// volume's own textures (denseVolumeBytes) for `emission` (the scene has voxel emission), both
/// filterings.
nlohmann::json scaleIndex(const std::vector<ScaleOutcome>& outcomes, bool emission,
                          const nlohmann::json& device, const std::string& commit);

}  // namespace svogi::tools
