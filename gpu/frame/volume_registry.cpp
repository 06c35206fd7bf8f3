#include "gpu/frame/volume_registry.hpp"

#include "core/error.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/octree/octree_frame_volume.hpp"

namespace svogi {

namespace {

std::unique_ptr<FrameVolume> makeDense(const Scene& scene, const RenderOptions& o) {
    DenseFrameVolumeOptions d;
    d.resolution = o.resolution;
    d.gridBounds = o.gridBounds;
    d.shadowResolution = o.shadow.resolution;
    d.memoryBudgetBytes = memoryBudgetOf(o);
    d.voxelize.memoryBudgetBytes = memoryBudgetOf(o);
    d.voxelize.mode = o.voxelize;
    d.voxelize.method = o.voxelizer;
    d.inject = o.inject;
    d.mip = o.mip;
    d.keepStaticPart = o.dynamicUpdate == DynamicUpdate::Partial;
    return std::make_unique<DenseFrameVolume>(scene, d);
}

std::unique_ptr<FrameVolume> makeOctree(const Scene& scene, const RenderOptions& o) {
    OctreeFrameVolumeOptions v;
    v.resolution = o.resolution;
    v.gridBounds = o.gridBounds;
    v.shadowResolution = o.shadow.resolution;
    v.octree.memoryBudgetBytes = memoryBudgetOf(o);
    v.octree.voxelize = o.voxelize;
    v.octree.voxelizer = o.voxelizer;
    v.octree.anisotropic = o.mip.anisotropic;
    v.octree.brickFormat = o.brickFormat;
    v.octree.keepStaticPart = o.dynamicUpdate == DynamicUpdate::Partial;
    v.inject = o.inject;
    return std::make_unique<OctreeFrameVolume>(scene, v);
}

}  // namespace

std::unique_ptr<FrameVolume> makeFrameVolume(const Scene& scene, const RenderOptions& options) {
    switch (options.volume) {
        case VolumeKind::Dense:
            return makeDense(scene, options);
        case VolumeKind::Octree:
            return makeOctree(scene, options);
    }
    throw Error("unknown volume kind");
}

}  // namespace svogi
