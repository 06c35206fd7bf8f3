#pragma once
// The viewer's input script (svogi view --script FILE, and what --record writes): a small text
// file of camera moves, settings changes, frames and screenshots, so that a session can be
// replayed exactly (docs/viewer.md lists the commands and the settings). One command per line,
// '#' starts a comment:
//
//   orbit AZ EL [about X Y Z]  the camera turns about the pivot X Y Z (degrees); without one,
//                          about the view ray's point nearest the scene's centre
//   look YAW PITCH         the view turns about the eye (degrees)
//   move RIGHT UP FORWARD  eye and target move (metres)
//   dolly FACTOR [about X Y Z]  the eye moves to FACTOR times its distance to the pivot
//   camera INDEX           the scene's camera INDEX
//   reset                  back to the start camera
//   set KEY VALUE          a setting (light radius, volume, mode, ...)
//   drag MESH DX DY DZ     dynamic mesh MESH (its name) moves by DX DY DZ (metres, world)
//   frames [N]             render N frames (1)
//   still                  render until the full-resolution frame is shown
//   screenshot FILE        the rendered image (.exr linear, .png sRGB), at full resolution
//   windowshot FILE.png    the window as shown, panel included
//   repeat N COMMAND ...   N times: COMMAND, then one frame
//   quit
//
// Camera moves and settings apply to the next frame; a frame whose camera moved is traced at
// the reduced resolution, the next one without a move at the full one.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace svogi {

enum class ViewCommandKind {
    Orbit,
    Look,
    Move,
    Dolly,
    Camera,
    Reset,
    Set,
    Drag,
    Frames,
    Still,
    Screenshot,
    WindowShot,
    Quit
};

struct ViewCommand {
    ViewCommandKind kind = ViewCommandKind::Frames;
    std::array<float, 3> values{};  ///< orbit, look: 2; move, drag: 3; dolly: 1
    /// orbit, dolly: the point turned about or moved towards (world metres), when given
    /// (`about X Y Z`: the viewer records the surface under the cursor)
    bool hasPivot = false;
    std::array<float, 3> pivot{};
    int count = 1;       ///< frames: N; camera: the index
    std::string key;     ///< set: the setting; drag: the mesh's name
    std::string value;   ///< set: its value; screenshot, windowshot: the file
    std::string source;  ///< "file:line", for the messages of errors it causes

    /// True for the commands that change the camera (a moving frame follows).
    bool movesCamera() const;
};

/// Parses a script; `source` names it in errors ("source:line: ..."). `repeat` is expanded.
/// Throws svogi::Error for an unknown command, a missing or malformed argument.
std::vector<ViewCommand> parseViewScript(std::string_view text, const std::string& source);
/// Reads and parses a script file; a missing file is an svogi::Error naming it.
std::vector<ViewCommand> loadViewScript(const std::string& path);
/// The command as one script line; floats are written with 9 significant digits, so that the
/// line parses back to the same values (a recorded session replays bit for bit).
std::string formatViewCommand(const ViewCommand& command);

}  // namespace svogi
