#pragma once
// The viewer's state without its window (svogi view): the scene as edited, the settings, the
// camera and one render pipeline per volume shown, driven by the commands of an input script
// (core/viewer/view_script.hpp) or of the panel, which emits the same commands. It needs a current
// OpenGL 4.5 context and nothing else, so that its tests run headless.
//
// Only what changed is recomputed: a camera move re-runs the G-buffer and the trace (at the
// reduced resolution while moving, at the full one on the next frame without a move); a light
// re-injects and re-filters; a material re-voxelizes; the resolution, the voxelizer mode and the
// filtering rebuild the pipeline. Each pipeline's stage plan says which stages ran and why the
// others did not.

#include "core/io/image.hpp"
#include "core/scene/scene.hpp"
#include "core/setting_names.hpp"
#include "core/viewer/view_camera.hpp"
#include "core/viewer/view_script.hpp"
#include "gpu/frame/render_pipeline.hpp"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace svogi::viewer {

struct ViewSessionOptions {
    RenderOptions render;  ///< width x height: the full image; volume: the one shown
    /// While the camera moves the trace runs at this fraction of each side, but never below
    /// 320x180 (or the full size when that is smaller).
    float movingScale = 0.25f;
    bool split = false;  ///< dense on the left half, octree on the right, the same camera
    /// Bracket each stage with glFinish, so that its CPU time is the device's wall time (as
    /// svogi bench does; it stalls the frame a little).
    bool profile = false;
};

/// What the last call to renderFrame did.
struct ViewFrame {
    bool rendered = false;  ///< false: nothing changed, the last image stands
    bool moving = false;    ///< the camera moved since the previous frame
    bool reduced = false;   ///< traced below the full size (a refining frame follows)
    int width = 0;
    int height = 0;
    std::string why;  ///< what made it render: "camera moved", "light changed", ...
};

class ViewSession {
  public:
    ViewSession(const Scene& scene, const ViewSessionOptions& options);

    /// Applies a camera move or a setting (orbit, look, move, dolly, camera, reset, set); the
    /// frame, screenshot and quit commands are the caller's. Throws svogi::Error naming the
    /// command's source for an unknown setting or a bad value; the session is unchanged then.
    void apply(const ViewCommand& command);
    /// A `set KEY VALUE` command (for the panel).
    void set(const std::string& key, const std::string& value);
    /// A `drag MESH DX DY DZ` command: the dynamic meshes named `mesh` move by `delta` (the
    /// pipelines re-voxelize only them). svogi::Error naming the dynamic meshes for a name
    /// that is none of them.
    void drag(const std::string& mesh, const glm::vec3& delta);
    /// The surface point seen at (x, y) of the last frame, fractions of its width and height
    /// from the top left (as a window's cursor): the G-buffer's position there; none over the
    /// background, outside the image or before the first frame.
    std::optional<glm::vec3> surfaceAt(float x, float y) const;
    /// The pivot of an orbit or a dolly started at (x, y): the surface there, else the camera's
    /// default pivot (the view ray's point nearest the scene's centre,
    /// core/viewer/view_camera.hpp).
    glm::vec3 pivotAt(float x, float y) const;
    /// The names of the scene's dynamic meshes (each once), for the panel.
    std::vector<std::string> dynamicMeshNames() const;

    /// Renders one frame when something changed or the last frame was a reduced one; returns
    /// what it did.
    const ViewFrame& renderFrame();
    /// True while the last frame is a reduced one (a refining frame comes next).
    bool refining() const { return m_last.reduced; }
    /// Renders the full-resolution frame if the last one is not, and returns it: the shown
    /// volume's image, or dense | octree halves in the split view (left half dense).
    Image readImage();

    /// The pipelines that are shown: one, or dense and octree in the split view.
    bool split() const { return m_options.split; }
    VolumeKind volume() const { return m_options.render.volume; }
    /// The pipeline of a volume shown (svogi::Error when it is not).
    RenderPipeline& pipeline(VolumeKind kind);
    bool hasPipeline(VolumeKind kind) const;
    /// A stage's reason in the session's words: a setting changed with `set` is named as that
    /// command ("set bounces 1"), the others as their flag (describe() under namer()).
    std::string reasonWords(const SkipReason& reason) const;
    /// The size of the full-resolution frame; setFullSize follows a window resize.
    std::pair<int, int> fullSize() const {
        return {m_options.render.width, m_options.render.height};
    }
    void setFullSize(int width, int height);
    /// The trace size while moving.
    std::pair<int, int> movingSize() const;

    const Scene& scene() const { return m_scene; }
    const ViewSessionOptions& options() const { return m_options; }
    const ViewCamera& camera() const { return m_camera; }
    const ViewFrame& lastFrame() const { return m_last; }

  private:
    enum class Change { None, Camera, Trace, Lights, Materials, Rebuild, Shown };
    // Changes only m_options, m_scene.lights and m_scene.materials: set() puts those back
    // when a value is refused.
    Change applySetting(const std::string& key, const std::string& value);
    void markChanged(Change change);
    std::unique_ptr<RenderPipeline>& slot(VolumeKind kind);
    const std::unique_ptr<RenderPipeline>& slot(VolumeKind kind) const {
        return kind == VolumeKind::Dense ? m_dense : m_octree;
    }
    glm::vec3 pivotOf(const ViewCommand& command) const;
    void ensurePipelines();

    // The one scene the session edits and its pipelines render (the split view's two share
    // it): an edit changes it once and tells each pipeline what changed.
    std::shared_ptr<Scene> m_sharedScene;
    Scene& m_scene;  // *m_sharedScene
    ViewSessionOptions m_options;
    ViewCamera m_camera;
    Bounds3f m_bounds;  // of the scene as edited, for the default pivot
    std::unique_ptr<RenderPipeline> m_dense;
    std::unique_ptr<RenderPipeline> m_octree;
    ViewFrame m_last;
    bool m_cameraMoved = false;
    bool m_dirty = true;  // the first frame renders
    std::string m_why = "first frame";
    // The settings a set command changed: messages name them "set KEY", the others by the
    // flag that carried them (core/setting_names.hpp).
    std::vector<std::string> m_setKeys;
    std::string settingName(std::string_view key, std::string_view value) const;
    SettingNamer namer() const;  // settingName, for a SettingNamerScope
};

}  // namespace svogi::viewer
