#pragma once
// The image files and <texture type="bitmap"> elements of the Mitsuba export
// (core/io/mitsuba_export.hpp): each material texture baked with its factors into what Mitsuba's
// plugins read, and the bitmap element that samples it as core/scene/texture_sampling.hpp does.
//   base colour    PNG, sRGB (raw false): texel x factor (x a mesh's mean COLOR_0, see below);
//                  the texture's own bytes where that product is white
//   alpha mask     PNG, grey, raw, nearest: texture alpha x factor alpha >= cutoff
//   emission       EXR, linear float (raw): sRGB-decoded texel x emissiveFactor x strength,
//                  the area emitter's radiance in svogi's units
//   roughness      EXR, linear float grey (raw): G / 255 x roughness factor
//   metallic       EXR, linear float grey (raw): B / 255 x metallic factor
//   normal map     PNG as is (raw) for normalScale 1; otherwise EXR of
//                  ((2 c - 1) (scale, scale, 1) + 1) / 2, which Mitsuba's normalmap decodes
//                  as 2 v - 1 and normalizes: glTF's normalize((2 c - 1) (scale, scale, 1))
// Every bitmap carries its TextureRef's sampler and transform: wrap_mode repeat, mirror or
// clamp (Mitsuba has one mode for both axes: wrapS), filter_type bilinear or nearest (the
// magFilter: Mitsuba has no mip maps, its pixel samples average a minified texture), and
// to_uv = the 2D affine map of TextureRef::transformUv. Mitsuba's uv has glTF's origin (v = 0
// at the image's top row) and the PLY keeps the uvs as they are, so to_uv needs no flip.

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace svogi {

class OutputFiles;

/// TextureRef::transformUv as a 3x3 affine matrix (column-major, glm): uv' = M (u, v, 1).
glm::mat3 textureTransformMatrix(const TextureRef& ref);

/// Mitsuba's wrap_mode and filter_type for a TextureRef.
const char* mitsubaWrapMode(TextureWrap wrap);
const char* mitsubaFilterType(TextureFilter filter);

/// <texture type="bitmap" name="parameter"> reading `file` with `ref`'s sampler and
/// transform; `raw` for data (not sRGB-decoded); `nearest` forces nearest filtering (masks).
std::string mitsubaBitmapXml(const std::string& parameter, const std::string& file,
                             const TextureRef& ref, bool raw, bool nearest = false);

/// The ways a texture use cannot be reproduced by Mitsuba's bitmap (wrap modes that differ per
/// axis, nearest minification with bilinear magnification), worded for the export notes;
/// `use` names it ("material 'brick' base colour texture").
std::vector<std::string> mitsubaSamplerLimits(const TextureRef& ref, const std::string& use);

/// Bakes and writes a scene's material textures under `folder`/textures, each file once.
class MitsubaTextureWriter {
  public:
    MitsubaTextureWriter(const Scene& scene, const std::filesystem::path& folder,
                         OutputFiles& files);

    /// Base colour texture x factor x `tint` (a mesh's mean vertex colour, 1 for none): sRGB
    /// RGB PNG. `key` names the file when the tint is not white (a mesh's own bake).
    std::string baseColor(int material, const glm::vec3& tint = glm::vec3(1.0f),
                          const std::string& key = {});
    /// glTF's alpha mask as binary opacity: texture alpha x factor alpha >= cutoff.
    std::string alphaMask(int material);
    /// The emissive texture x emission(): linear RGB radiance.
    std::string emission(int material);
    /// The metallic-roughness texture's G x roughness (`metallic` false) or B x metallic.
    std::string roughnessOrMetallic(int material, bool metallic);
    /// The normal map with normalScale applied.
    std::string normalMap(int material);

    /// Image files written.
    int count() const { return static_cast<int>(m_written.size()); }

  private:
    const Texture& textureOf(const TextureRef& ref) const;
    void writePng(const std::string& name, int width, int height, int channels,
                  const std::vector<std::uint8_t>& bytes);
    void writeExr(const std::string& name, int width, int height, const std::vector<float>& rgba);
    bool written(const std::string& name) const { return m_written.contains(name); }

    const Scene& m_scene;
    std::filesystem::path m_folder;
    OutputFiles& m_files;
    std::set<std::string> m_written;
};

}  // namespace svogi
