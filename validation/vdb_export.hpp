#pragma once
// The voxel grid as an OpenVDB file, for Blender, Houdini or any OpenVDB tool: a plain CPU
// description of a dense volume (VoxelGridExport: what `svogi export` downloads from the GPU),
// written as sparse OpenVDB grids and read back for tests. This header includes no OpenVDB and
// no OpenGL, so that tools and tests need neither.
//
// Grids written (only occupied voxels, opacity > 0, are active; every grid has the same active
// set, background 0; float values are stored in full precision, not half):
//
// | grid     | type      | class       | vector type         | value                              |
// |----------|-----------|-------------|---------------------|------------------------------------|
// | density  | FloatGrid | fog volume  | -                   | opacity, 0..1                      |
// | albedo   | Vec3SGrid | unknown     | invariant           | linear base colour, 0..1           |
// | normal   | Vec3SGrid | unknown     | covariant normalize | unit normal (world)                |
// | radiance | Vec3SGrid | unknown     | invariant           | outgoing radiance, W m^-2 sr^-1,   |
// |          |           |             |                     | not premultiplied by opacity       |
// | emission | Vec3SGrid | unknown     | invariant           | emitted radiance; only when given  |
//
// Transform (vdbGridTransform): OpenVDB indexes cell *centres* (index (i,j,k) is the point
// xform(i,j,k)), svogi indexes boxes. The transform is linear with voxel size h, translated by
// origin + h/2, so OpenVDB index (i,j,k) is the centre of svogi voxel (i,j,k): the indices
// coincide and world positions are in the scene's units (metres). The same transform places
// the distance field of validation/openvdb_reference.hpp.
//
// File metadata (VdbFileContents::metadata keys): "svogi_version" (string), "scene" (string),
// "resolution" (int, N), "voxelize" (string, "thin" or "conservative"), "world_origin" (vec3d,
// the min corner of voxel (0,0,0), metres), "voxel_size" (double, h, metres), "radiance"
// (string: what the radiance grid holds).
//
// Errors: svogi::Error naming the file for a path without the .vdb extension, a folder or file
// that cannot be written, or a file that cannot be read as OpenVDB; svogi::Error naming the
// array for data of the wrong size or with non-finite values.

#include "core/grid/voxel_grid_map.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace svogi {

/// The svogi version written into exported files (the CMake project version; not a compile
/// definition yet).
inline constexpr const char* kSvogiVersion = "0.1.0";

/// A dense voxel volume on the CPU. Every array is either N^3 long, in linear index order
/// i + N*(j + N*k) (VoxelGridMap::linearIndex), or, for emission only, empty. Dense rather than
/// a list of occupied voxels because that is the layout of the GPU textures it comes from; the
/// writer keeps only the occupied voxels.
struct VoxelGridExport {
    VoxelGridMap grid{glm::dvec3(0.0), 1.0, 1};
    std::vector<float> opacity;       ///< 0..1; 0 = empty (not written)
    std::vector<glm::vec3> albedo;    ///< linear rgb, 0..1
    std::vector<glm::vec3> normal;    ///< unit, world space
    std::vector<glm::vec3> emission;  ///< emitted radiance; empty = no emission grid
    std::vector<glm::vec3> radiance;  ///< outgoing radiance, not premultiplied by opacity

    /// An N^3 volume of empty voxels (emission left empty).
    static VoxelGridExport empty(const VoxelGridMap& grid);
    /// Number of voxels with opacity > 0.
    std::size_t occupiedCount() const;
    /// Throws svogi::Error naming the array for a wrong size, a non-finite value or an opacity
    /// outside [0, 1].
    void validate() const;
};

/// What the file says about where the volume came from (written as file metadata together with
/// the grid's resolution, origin and voxel size).
struct VdbExportMetadata {
    std::string sceneName;
    std::string voxelize = "thin";  ///< "thin" or "conservative"
    /// What the radiance grid holds, in words (e.g. "direct light injected from the scene's
    /// lights").
    std::string radiance = "outgoing radiance, not premultiplied by opacity";
};

/// The OpenVDB index-to-world map of a svogi grid, as plain numbers: index (i,j,k) goes to
/// indexZeroWorld + voxelSize * (i,j,k), which is VoxelGridMap::voxelCenter((i,j,k)).
struct VdbGridTransform {
    double voxelSize = 1.0;
    glm::dvec3 indexZeroWorld{0.0};  ///< origin + h/2: the centre of svogi voxel (0,0,0)
};
VdbGridTransform vdbGridTransform(const VoxelGridMap& map);

/// Writes the grids of the table above and the metadata to `path` (overwritten). Throws
/// svogi::Error (see the file comment).
void writeVdbFile(const std::filesystem::path& path, const VoxelGridExport& data,
                  const VdbExportMetadata& metadata);

/// One grid of a file, as read back.
struct VdbGridContents {
    std::string name;
    std::string valueType;   ///< OpenVDB's type name: "float", "vec3s", ...
    std::string gridClass;   ///< "fog volume", "level set", "staggered", "unknown"
    std::string vectorType;  ///< "invariant", "covariant normalize", ...; "" for scalar grids
    bool uniformLinearTransform = false;  ///< a linear transform with equal scale on each axis
    double voxelSize = 0.0;               ///< world size of one index step (x axis)
    /// The active voxels in VoxelGridMap::linearIndex order (z, then y, then x), tiles
    /// expanded to their voxels; their values (scalar grids: the value in x, y = z = 0); and
    /// their world positions through the grid's own transform.
    std::vector<glm::ivec3> voxels;
    std::vector<glm::vec3> values;
    std::vector<glm::dvec3> world;
};

/// A whole file: its grids (sorted by name, as OpenVDB lists them) and its metadata (strings,
/// numbers, and vectors as arrays of numbers).
struct VdbFileContents {
    std::vector<VdbGridContents> grids;
    nlohmann::json metadata = nlohmann::json::object();

    /// The grid of that name, or nullptr.
    const VdbGridContents* find(const std::string& name) const;
};

/// Reads the file metadata and every grid (voxels and values only for FloatGrid and Vec3SGrid;
/// other types are listed with their name, type and transform). Throws svogi::Error naming the
/// file when it is missing or not an OpenVDB file.
VdbFileContents readVdbFile(const std::filesystem::path& path);

}  // namespace svogi
