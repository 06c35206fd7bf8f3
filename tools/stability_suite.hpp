#pragma once
// The stability suite of `svogi bench stability` (docs/testing.md, "Edge cases"): scenes and
// settings at the edges of what the frame can do, each rendered through both volumes and checked
// for what it must give. A case either renders (every pixel finite, and within a stated bound of
// the case it must equal where one exists) or is refused with an svogi::Error that says why
// (checked by the words the message must hold). Anything else is a failed row: a wrong
// refusal, non-finite pixels, an image that drifted, or a case that rendered where it cannot.

#include <functional>
#include <string>
#include <vector>

namespace svogi::tools {

struct StabilityOptions {
    int maxResolution = 256;  ///< the grid rows go 4, 8, ... up to this
    int imageSize = 32;       ///< square images
    std::string meshDir;      ///< CGAL's data set (data/meshes); its rows are skipped without it
};

struct StabilityRow {
    std::string group;     ///< geometry, grid, cones, lights and camera, emission
    std::string name;      ///< the case
    std::string expected;  ///< "renders", "renders as <case> (RMSE <= b of its mean)", "refused"
    std::string volume;    ///< octree or dense
    std::string outcome;   ///< what happened, with the image mean or the error's message
    bool passed = false;
    bool skipped = false;  ///< the case needs a file this machine lacks
};

/// Runs every case through both volumes on the current GL context; `progress` gets each row as
/// it is done.
std::vector<StabilityRow> runStabilitySuite(
    const StabilityOptions& options, const std::function<void(const StabilityRow&)>& progress);

/// The rows as a Markdown table: one line per case, the octree's and the dense volume's
/// outcome side by side.
std::string stabilityTable(const std::vector<StabilityRow>& rows);

}  // namespace svogi::tools
