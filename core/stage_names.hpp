#pragma once
// Every stage's name, once: what GpuTimer's scopes, the stage plan, the reports and the bench's
// figures call it (docs/stage_plan.md). A stage times itself and is planned under the same
// name, and the bench groups the names it sums (voxels, light, trace) from this table, so a
// new stage is one line here.

#include <array>
#include <string_view>

namespace svogi {

/// Which of a frame's figures a stage counts in (the bench's "voxels", "relight" and "trace").
enum class StageGroup {
    Voxels,      ///< voxelization and the octree's structure: rebuilt when geometry changes
    ShadowMaps,  ///< the lights' shadow maps
    Light,       ///< injection and filtering: what a moved light costs the volume
    Bounce,      ///< more bounces in the voxels
    Trace,       ///< the camera's G-buffer, cone trace and gather filter
    Term,        ///< a term of the cone trace, planned but timed with cone_trace
    Other,       ///< not part of a frame (validation, the viewer's window)
};

namespace stage {
inline constexpr const char* kVoxelize = "voxelize";
inline constexpr const char* kVoxelizeResolve = "voxelize_resolve";
inline constexpr const char* kVoxelizeFragments = "voxelize_fragments";
inline constexpr const char* kOctreeBuild = "octree_build";
inline constexpr const char* kOctreeLeaves = "octree_leaves";
inline constexpr const char* kOctreeCells = "octree_cells";
inline constexpr const char* kShadowMaps = "shadow_maps";
inline constexpr const char* kInjectLight = "inject_light";
inline constexpr const char* kOctreeInject = "octree_inject";
inline constexpr const char* kMipFilter = "mip_filter";
inline constexpr const char* kMipFilterDirectional = "mip_filter_directional";
inline constexpr const char* kOctreeFilter = "octree_filter";
inline constexpr const char* kVoxelBounce = "voxel_bounce";
inline constexpr const char* kGBuffer = "gbuffer";
inline constexpr const char* kConeTrace = "cone_trace";
inline constexpr const char* kIndirectFilter = "indirect_filter";
inline constexpr const char* kDirectLight = "direct_light";
inline constexpr const char* kShadowMapLookups = "shadow_map_lookups";
inline constexpr const char* kShadowCones = "shadow_cones";
inline constexpr const char* kDiffuseCones = "diffuse_cones";
inline constexpr const char* kSpecularCone = "specular_cone";
inline constexpr const char* kEmission = "emission";
inline constexpr const char* kSolidVoxelize = "solid_voxelize";
inline constexpr const char* kPresent = "present";
}  // namespace stage

struct StageName {
    std::string_view name;
    StageGroup group;
};

/// Every stage, in the order a frame runs them.
inline constexpr std::array kStageNames = {
    StageName{stage::kVoxelize, StageGroup::Voxels},
    StageName{stage::kVoxelizeResolve, StageGroup::Voxels},
    StageName{stage::kVoxelizeFragments, StageGroup::Voxels},
    StageName{stage::kOctreeBuild, StageGroup::Voxels},
    StageName{stage::kOctreeLeaves, StageGroup::Voxels},
    StageName{stage::kOctreeCells, StageGroup::Voxels},
    StageName{stage::kShadowMaps, StageGroup::ShadowMaps},
    StageName{stage::kInjectLight, StageGroup::Light},
    StageName{stage::kOctreeInject, StageGroup::Light},
    StageName{stage::kMipFilter, StageGroup::Light},
    StageName{stage::kMipFilterDirectional, StageGroup::Light},
    StageName{stage::kOctreeFilter, StageGroup::Light},
    StageName{stage::kVoxelBounce, StageGroup::Bounce},
    StageName{stage::kDirectLight, StageGroup::Term},
    StageName{stage::kShadowMapLookups, StageGroup::Term},
    StageName{stage::kShadowCones, StageGroup::Term},
    StageName{stage::kDiffuseCones, StageGroup::Term},
    StageName{stage::kSpecularCone, StageGroup::Term},
    StageName{stage::kEmission, StageGroup::Term},
    StageName{stage::kGBuffer, StageGroup::Trace},
    StageName{stage::kConeTrace, StageGroup::Trace},
    StageName{stage::kIndirectFilter, StageGroup::Trace},
    StageName{stage::kSolidVoxelize, StageGroup::Other},
    StageName{stage::kPresent, StageGroup::Other},
};

/// The group of stage `name`; Other for a name the table does not hold.
constexpr StageGroup stageGroup(std::string_view name) {
    for (const StageName& s : kStageNames)
        if (s.name == name)
            return s.group;
    return StageGroup::Other;
}

}  // namespace svogi
