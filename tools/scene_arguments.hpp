#pragma once
// The scene argument shared by every subcommand that takes a scene (scene, render, export,
// validate, and later bench): a file path or the name of a built-in procedural scene, the
// options of the built-in Cornell box and, for the commands that light the scene, lights
// added from the command line.

#include "core/scene/scene.hpp"

#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace svogi {
class OutputPlan;
}

namespace svogi::tools {

/// "WIDTHxHEIGHT" (the --size of render and bench), each side 1 to 16384; throws svogi::Error
/// naming the value otherwise.
std::pair<int, int> parseImageSize(const std::string& text);

struct SceneArguments {
    std::string scene;                 ///< a file, or "cornell"
    std::vector<std::string> inserts;  ///< mesh files placed in the Cornell box
    float insertHeight = 0.25f;        ///< metres
    bool blocks = true;                ///< the Cornell box's two blocks

    // Light from the command line (commands that render: addLightingTo).
    std::vector<std::string> suns;    ///< "AZIMUTH,ELEVATION[,IRRADIANCE]" each
    std::vector<std::string> points;  ///< "X,Y,Z,INTENSITY[,RADIUS]" each
    bool defaultLight = true;         ///< a scene with no light source gets the default sun
    float lightRadius = 0.0f;         ///< with --light-radius: every point and spot light's (m)

    // Dynamic objects (addDynamicTo): meshes marked dynamic by name.
    std::vector<std::string> dynamicMeshes;
    std::string dynamicOffset;  ///< "X,Y,Z": the dynamic meshes moved by it (a path's point)

    // A camera from the command line (addViewTo): becomes camera 0.
    std::string eye;       ///< "X,Y,Z", empty for none
    std::string target;    ///< "X,Y,Z"
    float fovDeg = 60.0f;  ///< vertical field of view

    /// Registers the positional SCENE and the Cornell box options on a subcommand.
    void addTo(CLI::App& command);
    /// Registers --sun, --light, --no-default-light and --light-radius, and makes load() apply
    /// them.
    void addLightingTo(CLI::App& command);
    /// Registers --eye, --target and --fov (a camera placed from the command line); returns
    /// the --eye option so that a command can make it exclude its own camera choice.
    CLI::Option* addViewTo(CLI::App& command);
    /// Registers --dynamic NAME (repeatable) and makes load() mark those meshes dynamic.
    void addDynamicTo(CLI::App& command);
    /// Registers --dynamic-offset X,Y,Z (with addDynamicTo): load() moves the dynamic meshes by
    /// it, so that a command writes the scene as a frame of a --path shows it (svogi export).
    void addDynamicOffsetTo(CLI::App& command);
    /// Builds or loads the scene, then adds the lights and the camera asked for (when
    /// addLightingTo or addViewTo was called). Throws svogi::Error for bad input.
    Scene load() const;
    /// Adds the files named on the command line (the scene, every --insert) to a command's
    /// output plan as inputs, for the check before any work (docs/usage.md, "Outputs").
    void addInputsTo(OutputPlan& plan) const;

  private:
    bool m_lighting = false;
    CLI::Option* m_lightRadiusOption = nullptr;  ///< --light-radius, when registered
    void applyLighting(Scene& scene) const;
    void applyView(Scene& scene) const;
};

}  // namespace svogi::tools
