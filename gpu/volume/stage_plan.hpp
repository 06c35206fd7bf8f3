#pragma once
// The stage plan of a frame (docs/stage_plan.md): whether each stage ran, why a stage that did not
// run was left out, what part of its work a stage that ran did, and the GPU memory the plan did
// not allocate. The renderer and each volume write their stages' decisions into one plan, in the
// order the stages come; the report and the viewer's panel read it. No GL.

#include "gpu/volume/skip_reason.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace svogi {

/// Whether a stage ran in the last frame, and why not when it did not (describe() writes the
/// words); `detail` says what part of its work a stage that ran did, when it did not do all of it.
struct StageDecision {
    std::string stage;
    bool ran = false;
    SkipReason reason;
    std::string detail;
};

/// GPU memory the plan did not allocate: a structure that only a left-out stage reads.
struct MemoryLeftOut {
    std::string structure;
    std::optional<std::size_t> bytes;  ///< none when it is sized only when built (the octree)
    SkipReason reason;
    std::string note;  ///< the volume's words after the reason, e.g. when it is sized
};

/// The reason's words, followed by the note in parentheses when there is one.
std::string describe(const MemoryLeftOut& leftOut);

class StagePlan {
  public:
    /// Starts the plan of a frame. `progressName` non-empty: each stage that runs is logged at
    /// debug level as it starts ("NAME: stage"), for the long first frame of a large scene.
    void begin(std::string progressName);
    /// Records `stage`: run, or left out for `reasonIfSkipped`; `detail` is kept only for a
    /// stage that runs.
    void decide(const std::string& stage, bool run, const SkipReason& reasonIfSkipped,
                const std::string& detail = {});
    const std::vector<StageDecision>& decisions() const { return m_decisions; }
    /// The decision about `stage`; throws svogi::Error when the plan has none.
    const StageDecision& decision(const std::string& stage) const;

  private:
    std::vector<StageDecision> m_decisions;
    std::string m_progressName;
};

}  // namespace svogi
