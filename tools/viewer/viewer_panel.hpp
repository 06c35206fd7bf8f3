#pragma once
// The viewer's ImGui panel: every edit becomes a `set KEY VALUE` command
// (core/viewer/view_script.hpp), applied by the caller through ViewSession, so that the panel and a
// replayed script change the session the same way and --record can write the panel's edits. It also
// shows what the last frame did: the stages that ran and why the others did not, per-stage times,
// the frame time graph and the memory of each structure.

#include "core/viewer/view_script.hpp"
#include "tools/viewer/view_session.hpp"

#include <deque>
#include <map>
#include <string>
#include <vector>

namespace svogi::viewer {

struct PanelFrameStats {
    std::deque<float> frameMs;  ///< the latest frame times, oldest first (the graph)
    /// The mean frame time and the rate it makes, both over the same latest `frames` frames.
    float meanMs = 0.0f;
    float fps = 0.0f;
    int frames = 0;
};

/// The margin between the panel and the window's edges, pixels.
inline constexpr float kPanelMargin = 8.0f;
/// The panel's size when it first opens in a window of `window` pixels: a third of its width
/// (200 to 520, the panel's natural width) and its height less the margins, so that most of the
/// view shows (it opened at 520x700 whatever the window).
glm::vec2 panelFirstSize(const glm::vec2& window);

/// The panel's figures from the latest frame times (oldest first): the mean over the last
/// `window` of them (or all, when fewer) and 1000 / that mean.
PanelFrameStats panelFrameStats(const std::deque<float>& frameMs, std::size_t window = 30);

class ViewerPanel {
  public:
    /// Draws the panel (between ImGui::NewFrame and ImGui::Render) and returns the commands of
    /// the edits made in it this frame; `screenshot` is set when its button was pressed.
    std::vector<ViewCommand> draw(ViewSession& session, const PanelFrameStats& stats,
                                  bool& screenshot);
    /// The dynamic mesh that Ctrl + left drag moves (chosen in the panel; the first dynamic
    /// mesh until then), empty when the scene has none.
    std::string dragMesh(const ViewSession& session) const;

  private:
    void drawStages(ViewSession& session);
    // Per pipeline and stage: the GPU and CPU totals and samples at the last change, for the
    // time of the latest sample (the timer keeps running means).
    struct LastTiming {
        double gpuTotal = 0.0, cpuTotal = 0.0;
        std::uint64_t gpuSamples = 0, cpuSamples = 0;
        double gpuMs = 0.0, cpuMs = 0.0;
    };
    std::map<std::string, LastTiming> m_last;
    std::map<std::size_t, glm::vec2> m_sunAngles;  // light index -> azimuth, elevation (deg)
    std::string m_dragMesh;                        // empty: the first dynamic mesh
};

}  // namespace svogi::viewer
