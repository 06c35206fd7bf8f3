#pragma once
// The texture-sampling rule of a material's TextureRef, on the CPU: the reference that the
// voxelizers' and the G-buffer's GLSL (shaders/include/texture_ref.glsl) follow, so the CPU
// voxelizer (core/reference/cpu_voxelizer.hpp) and the surface attribute reference can be compared
// with the GPU texel for texel. No GL.
//
// The rule, level 0 (what the voxelizers read, and what the G-buffer reads when it magnifies):
//  1. uv: Mesh::uvs or Mesh::uvs1 by TextureRef::texCoord, interpolated; then
//     st = TextureRef::transformUv(uv) (KHR_texture_transform).
//  2. Filter: the reference's magFilter (a level-0 read is a magnification).
//     Nearest: texel (floor(s w), floor(t h)). Linear: the four texels around
//     (s w - 1/2, t h - 1/2), weighted bilinearly.
//  3. Wrap: on each texel index, as GL does: Repeat i mod n; ClampToEdge clamp(i, 0, n - 1);
//     MirroredRepeat p = i mod 2n, then p < n ? p : 2n - 1 - p. wrapS for x, wrapT for y.
//  4. Decode: each texel's RGB from sRGB to linear before filtering for colour uses (base
//     colour, emissive); as is (x / 255) for data uses (normal, metallic-roughness). Alpha is
//     always linear.
// Row 0 of Texture::rgba8 is t = 0 (texture coordinate origin at the first row, as glTF and
// GL uploads have it).

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

namespace svogi {

/// How a texture's RGB is decoded: colour (sRGB) or data (linear).
enum class TexelEncoding { Srgb, Linear };

/// Step 3: texel index i of a level n texels wide, wrapped by `wrap` into [0, n).
int wrapTexelIndex(long long i, int size, TextureWrap wrap);

/// One texel of `texture`, wrapped (step 3) and decoded (step 4), as linear RGBA.
glm::dvec4 fetchTexel(const Texture& texture, long long x, long long y, TextureWrap wrapS,
                      TextureWrap wrapT, TexelEncoding encoding);

/// Steps 2-4 at the transformed coordinate st with filter `filter`. A texture without texels
/// reads as white (1, 1, 1, 1).
glm::dvec4 sampleTextureAt(const Texture& texture, const TextureRef& ref, glm::dvec2 st,
                           TextureFilter filter, TexelEncoding encoding);

/// The whole rule for the (untransformed, interpolated) uv of the reference's texCoord.
glm::dvec4 sampleTextureRef(const Texture& texture, const TextureRef& ref, glm::dvec2 uv,
                            TexelEncoding encoding);

}  // namespace svogi
