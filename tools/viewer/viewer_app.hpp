#pragma once
// svogi view: the interactive viewer's window (GLFW), its input (mouse and keys, or a replayed
// input script) and its panel (ImGui, viewer_panel.hpp) around a ViewSession.

#include "core/scene/scene.hpp"
#include "tools/viewer/view_session.hpp"

#include <string>

namespace svogi::viewer {

struct ViewerOptions {
    ViewSessionOptions session;  ///< render.width x height: the window's size
    std::string script;          ///< an input script to replay first ("" for none)
    std::string record;          ///< write what happens as an input script ("" for none)
    std::string screenshot;      ///< with frames: write the render after that many frames, quit
    int frames = 0;              ///< > 0: quit after this many frames
    std::string stats;           ///< write the frame times as JSON at exit ("" for none)
    bool panel = true;           ///< show the ImGui panel (Tab toggles it)
};

/// Runs the viewer until its window closes or the script quits. Throws svogi::Error when the
/// window cannot be opened (the message points at svogi render) and for a bad script.
void runViewer(const Scene& scene, const ViewerOptions& options);

}  // namespace svogi::viewer
