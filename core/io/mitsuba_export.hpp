#pragma once
// The scene svogi renders, written as a Mitsuba 3 scene for a path-traced reference
// (tools/reference.py renders it). Everything comes from svogi's own scene model, so every
// scene svogi loads gets the same reference:
//   scene.xml           the scene (format 3.0.0), with $spp and $max_depth defaults
//   meshes/NNN.ply      one binary PLY per mesh: positions, normals, one uv set (TEXCOORD_1
//                       when every texture of its material reads it), COLOR_0 x base colour
//                       factor as float r g b (Mitsuba's "vertex_color" attribute)
//   textures/*.png|exr  the material textures baked with their factors
//   (core/io/mitsuba_textures.hpp) svogi_export.json   what was written, the camera, and every way
//   the reference differs
//                       from what svogi models (the notes)
// The mapping, and why each choice matches svogi's shading (shaders/cone_trace.comp.glsl):
//   - every BSDF is twosided: svogi shades the side a surface shows the camera;
//   - a material with roughness 1 and metallic 0 and no metallic-roughness texture is
//     `diffuse`, any other is `principled` (GGX, specular 0.5: F0 = 0.04 as svogi's; roughness
//     and metallic the factors or the baked G and B textures), both with the base colour
//     (texture x factor, or a `mesh_attribute` vertex_color texture where the mesh has COLOR_0
//     and the material no texture; with both, the texture x factor x the mesh's mean COLOR_0,
//     since Mitsuba 3 has no texture product: a note says so);
//   - a normal texture: `normalmap` (raw, normalScale baked) around the twosided BSDF; its
//     tangent frame is Mitsuba's own (dp/du, bitangent n x dp/du): a note says so, and where
//     svogi's bitangent is the opposite (tangent w -1, mirrored uvs);
//   - alpha mode mask: `mask` with the binary opacity alpha >= cutoff (nearest filtering);
//   - emissive surfaces: an `area` emitter of radiance emission() on the front (normal) side,
//     or the emissive texture x emission() as a linear bitmap (its mean radiance the
//     texture's mean x emission(), not emission(): as in svogi);
//   - every bitmap carries its sampler (wrap, filter) and KHR_texture_transform (to_uv); what
//     one bitmap cannot do (wrapS != wrapT, nearest minFilter, bilinear magFilter) and a material
//     that mixes TEXCOORD_0 and TEXCOORD_1 (a mesh has one uv set) are notes;
//   - point light: `point` of intensity colour x intensity (W/sr); with a radius, a sphere of
//     that radius with the same power (radiance I / (pi r^2)), for the soft shadows svogi
//     approximates with a cone;
//   - spot light: `svogi_spot` (a plugin that tools/reference.py registers) with svogi's own
//     falloff t^exponent, t = saturate((cos - cos outer) / (cos inner - cos outer)); Mitsuba's
//     `spot` falls off linearly in angle;
//   - directional light: `directional` of irradiance colour x intensity (W/m^2);
//   - a light that stands in for an emissive surface (Light::surfaceMaterial) is left out:
//     the reference has the real surface emitter;
//   - camera: to_world = inverse(lookAt(eye, target, up)) * diag(-1, 1, -1, 1) (GL looks down
//     -z with +x right; Mitsuba down +z with +x left), fov_axis y, box pixel filter.

#include "core/scene/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace svogi {

struct MitsubaExportOptions {
    int width = 512;   ///< film, pixels
    int height = 512;  ///< film, pixels
    int camera = 0;    ///< index into Scene::cameras (as RenderOptions::camera)
};

struct MitsubaExportResult {
    std::filesystem::path sceneFile;     ///< DIR/scene.xml
    std::filesystem::path metadataFile;  ///< DIR/svogi_export.json
    int meshes = 0;
    int textures = 0;        ///< image files written (base colours and masks)
    int emitters = 0;        ///< lights and emissive meshes
    std::string integrator;  ///< "path", or "volpath" when a material is alpha-masked
    /// Where the reference differs from what svogi models (a light's range window, a spot
    /// light's radius, blend materials rendered opaque, ...): printed and kept in the JSON.
    std::vector<std::string> notes;
};

class OutputFiles;

/// Writes the scene to `folder` (created if needed). Throws svogi::Error
/// naming the problem for a scene the reference cannot reproduce (a camera whose aspect ratio
/// is not the film's).
MitsubaExportResult writeMitsubaScene(const Scene& scene, const std::filesystem::path& folder,
                                      const MitsubaExportOptions& options);
/// The same, with the files staged in `files` (core/output_files.hpp): they are in place only
/// when the caller commits, together with its other outputs.
MitsubaExportResult writeMitsubaScene(const Scene& scene, const std::filesystem::path& folder,
                                      const MitsubaExportOptions& options, OutputFiles& files);

}  // namespace svogi
