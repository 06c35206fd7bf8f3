#pragma once
// Stage "voxelize" (dense path): one draw of the whole scene rasterizes every triangle on its
// dominant axis into an N x N framebuffer without attachments, and each fragment adds its
// voxel's attributes into fixed-point sums in a shader storage buffer; a compute pass
// ("voxelize_resolve") then divides the sums by the fragment counts into the DenseVolume's
// albedo, normal and emission textures. Integer sums are associative, so the result does not
// depend on the order of triangles or fragments: a shuffled scene gives bit-identical volumes.
// The rule and the quantisation are those of the CPU reference, core/reference/cpu_voxelizer.hpp,
// which states them (and their error bounds) in full.
//
// Determinism inside a fragment: the geometry shader puts each triangle's vertices in a
// canonical order (lexicographic in grid space) before computing anything and before emitting
// them, so every value a fragment computes depends on the triangle as a set of vertices, not
// on their order in the index buffer. The depth comes from a flat plane equation evaluated at
// the pixel centre, and the two projected voxel coordinates from the pixel itself, so that no
// interpolation round-off moves a fragment to a neighbouring voxel. Grid coordinates are
// computed in float with `precise` (no fused multiply-add), which the CPU reference reproduces
// bit for bit, so a surface lying exactly on a voxel face goes to the same side in both.
//
// The vertex and geometry shaders and the fragment shader's main() are shared with the
// octree path (step 3: a voxel-fragment list; step 4: a conservative mode): the fragment shader
// calls emitVoxelFragment(voxel, albedoOpacity, normal, emission), which
// shaders/include/voxel_output_dense.glsl implements for this stage (selected with
// SVOGI_VOXEL_OUTPUT).
//
// Modes (VoxelizeMode, both outputs):
//  - thin: plain rasterization, one voxel per covered pixel centre (the rule above).
//  - conservative: every voxel whose closed box meets the triangle (the exact set C of
//    core/reference/conservative_voxelizer.hpp), up to ties: near-touching within
//    kConservativeTieBracket (1e-4 voxel) counts as touching, so a face exactly on a voxel plane
//    marks the voxels on both sides, and zero-area triangles mark the voxels their points touch.
//    The geometry shader dilates the projected triangle (GL_NV_conservative_raster instead where
//    present, untested here) and the fragment shader tests each voxel of the pixel's column with an
//    exact triangle-box SAT (shaders/voxelize.{geom,frag}.glsl). A triangle still adds at most
//    one fragment to a voxel. Attributes are those of the pixel centre, extrapolated off the
//    triangle's edge (so an alpha mask is evaluated there too). The test's float round-off is
//    about 1e-7 N voxels, well inside the tolerance for the grids it is tested on (N <= 64)
//    and still below it at N = 256; beyond that the bracket should grow with N.
//
// Methods (VoxelizeMethod, both outputs): raster, the rasterizer as described above; compute,
// the triangle-parallel compute voxelizer of gpu/voxelize/voxelize_compute.hpp, which gives the
// 6-separating set in thin mode and the same set C in conservative mode, through the same
// output includes.
//
// Options (VoxelizeOptions):
// | key                 | default | unit  | meaning                                            |
// |---------------------|---------|-------|----------------------------------------------------|
// | memory_budget_bytes | 2 GiB   | bytes | largest accumulation buffer this stage may allocate |
// | mode                | "thin"  |       | "thin" or "conservative" (VoxelizeMode)            |
// | method              | raster  |       | "raster" or "compute" (VoxelizeMethod, see below)  |
// | large_triangle_columns | 256  | columns | compute: columns above which a work group      |
// |                     |         |       | shares a triangle (gpu/voxelize/voxelize_compute.hpp) |
//
// Inputs:
//  - GpuScene: vertex array (0 position, 1 normal, 2 uv, 3 material), materials SSBO at
//    SVOGI_MATERIAL_BINDING (read), base-colour sRGB texture array at unit SVOGI_BASE_COLOR_UNIT
//    (read, level 0, bilinear).
//  - DenseVolume::grid: the VoxelGridMap (origin, voxel size, N: a power of two).
// Outputs (DenseVolume, every texel written, empty voxels 0):
//  - albedo   RGBA8 image3D, write: mean linear base colour, a = mean opacity.
//  - normal   RGBA16F image3D, write: mean unit normal renormalised, w = 1 where occupied.
//  - emission RGBA16F image3D, write: mean emitted radiance (clamped to 65504, the largest
//    half); present iff the scene has an emissive material (the stage throws if it is
//    missing then, and clears it otherwise).
// Internal: the accumulation buffer (SSBO binding SVOGI_VOXEL_ACCUMULATOR_BINDING, layout below),
// kept between runs for reuse (releaseAccumulator() frees it), and a 4-byte status buffer.
//
// Slabs: the accumulation buffer holds the sums of one slab of D z-slices (N^2 * D * 32 bytes,
// 56 with emission), and the stage clears it, draws the whole scene, and resolves that slab,
// once per slab (N / D draws). Each voxel's sums are the same integers whatever D is, so the
// volume is bit-identical for every slab depth (tested against D = N). D is the deepest power
// of two whose buffer fits the device's GL_MAX_SHADER_STORAGE_BLOCK_SIZE and the memory budget
// (llvmpipe's 128 MiB: D = N up to 128^3, D = 32 at 256^3 with emission), or slab_depth when
// set; with more than one slab, "voxelize" and "voxelize_resolve" have one timer sample per
// slab.
//
// Limits: N must be a power of two of at least 2, within the device's viewport and 3D-texture
// limits; one z-slice of sums (N^2 * 32 or 56 bytes) must fit the device's storage-block limit
// and the memory budget. A voxel's 32-bit sums hold kVoxelMaxFragments fragments; since a triangle
// adds at most one fragment to a voxel, only scenes with more triangles than that are checked on
// the GPU (a read-back after the resolve), and throw if some voxel overflowed.

#include "core/grid/voxel_box.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize_compute.hpp"

#include "shaders/shared/voxelize_params.h"
#include "shaders/shared/voxelize_resolve_params.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace svogi {

/// Which voxels a triangle marks (see the header comment).
enum class VoxelizeMode {
    Thin,          ///< one voxel per covered pixel centre
    Conservative,  ///< every voxel whose closed box the triangle touches
};

/// How the voxels are found (see the header comment and gpu/voxelize/voxelize_compute.hpp).
enum class VoxelizeMethod {
    Raster,   ///< the rasterizer, on each triangle's dominant axis
    Compute,  ///< triangle-parallel compute with the Schwarz-Seidel tests
};

/// "thin" or "conservative".
const char* voxelizeModeName(VoxelizeMode mode);
/// Parses voxelizeModeName's words; throws svogi::Error naming `what` and the value otherwise.
VoxelizeMode parseVoxelizeMode(const nlohmann::json& value, std::string_view what);
/// "raster" or "compute".
const char* voxelizeMethodName(VoxelizeMethod method);
/// Parses voxelizeMethodName's words; throws svogi::Error naming `what` and the value otherwise.
VoxelizeMethod parseVoxelizeMethod(const nlohmann::json& value, std::string_view what);

/// The pass that both voxel outputs share (the dense sums here, the fragment list in
/// gpu/octree/voxel_fragment_list.hpp). Raster method: programs from voxelize.{vert,geom,frag}.glsl
/// with an output include chosen by defines, an N x N framebuffer without attachments, the draw
/// state (no culling, depth or scissor test, no multisampling; the caller's state is restored
/// after) and one draw of the whole scene. Compute method: VoxelizeCompute's program with the
/// same output include, and its two dispatches.
class VoxelizeDraw {
  public:
    /// `mode` and `method` are those of the programs it runs; largeTriangleColumns configures
    /// the compute method (VoxelizeCompute).
    explicit VoxelizeDraw(
        VoxelizeMode mode = VoxelizeMode::Thin, VoxelizeMethod method = VoxelizeMethod::Raster,
        std::uint32_t largeTriangleColumns = VoxelizeCompute::kDefaultLargeTriangleColumns);

    /// A program; `defines` select the output (SVOGI_VOXEL_OUTPUT) and configure it, `mode`
    /// the coverage (SVOGI_VOXELIZE_CONSERVATIVE), `method` raster or compute.
    static ShaderProgram compile(const std::string& label, std::vector<ShaderDefine> defines,
                                 VoxelizeMode mode = VoxelizeMode::Thin,
                                 VoxelizeMethod method = VoxelizeMethod::Raster);
    /// Whether conservative draws use GL_NV_conservative_raster (present on this device).
    static bool hasHardwareConservativeRaster();
    /// Throws svogi::Error, its message prefixed with `stage`, when N is not a power of two
    /// >= 2 or exceeds the device's largest projection (viewport and framebuffer limits).
    static void checkResolution(int resolution, std::string_view stage);

    /// Sets the parameters (`output`'s members of the output, the slab or the fragment
    /// capacity, completed with the grid, the mode's and, when emissionUnit > 0, emissionScale
    /// = 1 / emissionUnit) and voxelizes the scene once with `program` (compiled for mode() and
    /// method()). The caller binds the output's buffers first and issues the barrier after.
    /// `part` chooses the meshes (all, static or dynamic).
    void draw(const GpuScene& scene, const VoxelGridMap& grid, ShaderProgram& program,
              double emissionUnit, VoxelizeParams output, ScenePart part = ScenePart::All);

    /// The mode given at construction.
    VoxelizeMode mode() const { return m_mode; }
    /// The method given at construction.
    VoxelizeMethod method() const { return m_method; }
    /// The compute method's state (its last run's large triangles).
    const VoxelizeCompute& compute() const { return m_compute; }

  private:
    VoxelizeMode m_mode = VoxelizeMode::Thin;
    VoxelizeMethod m_method = VoxelizeMethod::Raster;
    VoxelizeCompute m_compute;
    UniformBlock<VoxelizeParams> m_params;  // set before each draw (and each compute pass)
    GlFramebuffer m_framebuffer;
    int m_framebufferSize = 0;
};

/// What a VoxelizeStage run voxelizes (dynamic objects, core/scene/dynamic_objects.hpp).
enum class VoxelizeUpdate {
    Full,        ///< every mesh
    KeepStatic,  ///< every mesh, keeping the static meshes' sums of the whole grid
    Dynamic,     ///< the kept static sums plus the dynamic meshes, in the slabs they reach
};

struct VoxelizeOptions {
    /// Largest accumulation buffer the stage may allocate, in bytes.
    std::size_t memoryBudgetBytes = std::size_t{2} << 30;
    /// Thin or conservative coverage.
    VoxelizeMode mode = VoxelizeMode::Thin;
    /// The rasterizer or the compute voxelizer.
    VoxelizeMethod method = VoxelizeMethod::Raster;
    /// Compute method: columns above which a triangle is shared by a work group.
    std::uint32_t largeTriangleColumns = VoxelizeCompute::kDefaultLargeTriangleColumns;
    /// z-slices per accumulation slab, a power of two; 0: the deepest that fits (see the
    /// header comment). Larger than N means N.
    int slabDepth = 0;

    /// {"memory_budget_bytes": ..., "mode": "conservative", "slab_depth": D, "method":
    /// "compute", "large_triangle_columns": C} ("mode" only when not thin, "slab_depth" only
    /// when set, "method" and "large_triangle_columns" only for the compute method).
    nlohmann::json toJson() const;
    /// Parses what toJson() writes; missing keys keep their defaults, an unknown key or a
    /// value of the wrong type throws svogi::Error naming it.
    static VoxelizeOptions fromJson(const nlohmann::json& json);
};

class VoxelizeStage {
  public:
    /// Accumulator layout: kWordsPerVoxel uint32 words per voxel (AoS), voxel v at words
    /// linearIndex(v) * words: count, albedo r g b opacity sums (units of 1/255), normal x y z
    /// sums (round((n + 1) * 511)), and with emission (lo, hi) 64-bit sums for r, g, b in units
    /// of emissionUnit().
    static constexpr std::uint32_t kWordCount = 0;
    static constexpr std::uint32_t kWordAlbedo = 1;
    static constexpr std::uint32_t kWordNormal = 5;
    static constexpr std::uint32_t kWordEmission = 8;
    static constexpr std::uint32_t kWordsPerVoxel = 8;
    static constexpr std::uint32_t kWordsPerVoxelWithEmission = 14;

    /// Compiles the programs (both variants, with and without emission).
    explicit VoxelizeStage(const VoxelizeOptions& options = {});

    /// Voxelizes the scene into volume.albedo, volume.normal and volume.emission over
    /// volume.grid. Throws svogi::Error (before any GPU work) for settings that cannot work:
    /// see checkSettings, and a volume whose textures do not match its grid or the scene.
    /// With a timer, times "voxelize" (clear and draw) and "voxelize_resolve".
    ///
    /// Dynamic objects: a KeepStatic run also keeps the static meshes' sums of the whole grid
    /// (staticSumsBytes(), checked against the memory budget); a Dynamic run after it works only
    /// on `dynamicBox`, the voxels the dynamic meshes left or entered: in each slab that meets
    /// it, it copies the static sums of the box's z-slices back, adds the dynamic meshes and
    /// resolves the box's voxels only. The integer sums make the volume bit-identical to a Full
    /// run over the moved scene.
    void run(const GpuScene& scene, DenseVolume& volume, GpuTimer* timer = nullptr,
             VoxelizeUpdate update = VoxelizeUpdate::Full, const VoxelBox& dynamicBox = {});
    /// Slabs the last run voxelized, and the voxels it resolved.
    int lastSlabs() const { return m_lastSlabs; }
    std::uint64_t lastResolvedVoxels() const { return m_lastResolved; }
    /// Bytes of the kept static sums (0 until a KeepStatic run).
    std::size_t staticSumsBytes() const { return m_staticSums.size(); }

    /// Throws svogi::Error naming the problem when N^3 cannot be voxelized on this device:
    /// N not a power of two >= 2, beyond the viewport or 3D-texture limits, a slab_depth that
    /// is not a power of two, or no slab (not even one z-slice) within
    /// GL_MAX_SHADER_STORAGE_BLOCK_SIZE and the memory budget.
    void checkSettings(int resolution, bool withEmission) const;
    /// The slab depth D run() uses for N^3 (checkSettings' rules).
    int slabDepth(int resolution, bool withEmission) const;
    /// Bytes of the accumulation buffer for slabs of D z-slices of an N^3 grid (D = N: the
    /// whole grid in one block).
    static std::size_t accumulatorBytes(int resolution, bool withEmission, int slabDepth);
    /// Bytes of the accumulation buffer run() allocates for N^3.
    std::size_t accumulatorBytesFor(int resolution, bool withEmission) const {
        return accumulatorBytes(resolution, withEmission, slabDepth(resolution, withEmission));
    }

    const VoxelizeOptions& options() const { return m_options; }
    /// The accumulation buffer of the last run (empty before the first or after release).
    const GlBuffer& accumulator() const { return m_accumulator; }
    /// Words per voxel in accumulator().
    std::uint32_t accumulatorWordsPerVoxel() const { return m_wordsPerVoxel; }
    /// The emission fixed-point unit of the last run (0 without emission).
    double emissionUnit() const { return m_emissionUnit; }
    /// Compute method: the triangles the last run gave to the large-triangle pass (a read-back;
    /// for tests and reports).
    std::uint32_t lastLargeTriangles() const { return m_drawPass.compute().lastLargeTriangles(); }
    /// Frees the accumulation buffer; the next run allocates it again.
    void releaseAccumulator();
    /// GPU bytes the stage holds between runs.
    std::size_t bytes() const {
        return m_accumulator.size() + m_staticSums.size() + m_status.size() +
               m_drawPass.compute().bytes();
    }

  private:
    VoxelizeOptions m_options;
    ShaderProgram m_draw[2];                              // [withEmission]
    ShaderProgram m_resolve[2];                           // [withEmission]
    UniformBlock<VoxelizeResolveParams> m_resolveParams;  // set before each slab's resolve
    VoxelizeDraw m_drawPass;
    GlBuffer m_accumulator;
    GlBuffer m_staticSums;  // KeepStatic: the static meshes' sums of the whole grid
    GlBuffer m_status;
    int m_lastSlabs = 0;
    std::uint64_t m_lastResolved = 0;
    std::uint32_t m_wordsPerVoxel = 0;
    double m_emissionUnit = 0.0;
};

}  // namespace svogi
