#include "tools/bench_scale.hpp"

#include "gpu/voxelize/dense_volume.hpp"

#include <map>

namespace svogi::tools {

nlohmann::json scaleIndex(const std::vector<ScaleOutcome>& outcomes, bool emission,
                          const nlohmann::json& device, const std::string& commit) {
    std::map<int, nlohmann::json> points;
    for (const ScaleOutcome& o : outcomes) {
        const int n = o.cell.resolution;
        nlohmann::json& point = points[n];
        if (point.is_null()) {
            // Computed for both filterings, as the octree's report does: what the dense path
            // would allocate for its textures over the same grid.
            point = {{"resolution", n},
                     {"dense_bytes_computed",
                      {{"anisotropic", denseVolumeBytes(n, emission, true)},
                       {"isotropic", denseVolumeBytes(n, emission, false)}}},
                     {"cells", nlohmann::json::array()}};
        }
        nlohmann::json cell = {{"index", o.cell.index},
                               {"label", o.cell.label()},
                               {"volume", o.cell.volume},
                               {"status", o.refusal.empty() ? "ran" : "refused"}};
        if (o.refusal.empty())
            cell["record"] = o.record;
        else
            cell["reason"] = o.refusal;
        point["cells"].push_back(cell);
    }
    nlohmann::json list = nlohmann::json::array();
    for (auto& [n, point] : points)
        list.push_back(std::move(point));
    const BenchCell& first = outcomes.front().cell;
    return {{"schema", kScaleSchema},
            {"scene", first.scene},
            {"filtering", first.anisotropic ? "anisotropic" : "isotropic"},
            {"brick_format", brickFormatName(first.brickFormat)},
            {"width", first.width},
            {"height", first.height},
            {"commit", commit},
            {"device", device},
            {"points", list}};
}

}  // namespace svogi::tools
