#include "gpu/volume/stage_plan.hpp"

#include "core/error.hpp"

#include <spdlog/spdlog.h>

namespace svogi {

void StagePlan::begin(std::string progressName) {
    m_decisions.clear();
    m_progressName = std::move(progressName);
}

std::string describe(const MemoryLeftOut& leftOut) {
    const std::string words = describe(leftOut.reason);
    return leftOut.note.empty() ? words : fmt::format("{} ({})", words, leftOut.note);
}

void StagePlan::decide(const std::string& stage, bool run, const SkipReason& reason,
                       const std::string& detail) {
    m_decisions.push_back({stage, run, run ? SkipReason() : reason, run ? detail : std::string()});
    // Progress for the long first frame (voxelizing a large scene takes a while on llvmpipe),
    // at debug level (-v): a line per stage of every render is noise otherwise.
    if (run && !m_progressName.empty())
        spdlog::debug("{}: {}", m_progressName, stage);
}

const StageDecision& StagePlan::decision(const std::string& stage) const {
    for (const StageDecision& d : m_decisions)
        if (d.stage == stage)
            return d;
    throw Error(fmt::format("the last frame's plan has no stage '{}'", stage));
}

}  // namespace svogi
