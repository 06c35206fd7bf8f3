#pragma once
// Reading glTF accessors for the glTF loader (internal to core/): every accessor, sparse
// substitution and bufferView is checked against the size of the data it points into, so a
// corrupt file yields an Error naming the file and the accessor, never a read out of bounds.

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace svogi {

class GltfAccessorReader {
  public:
    GltfAccessorReader(std::string path, const tinygltf::Model& model)
        : m_path(std::move(path)), m_model(model) {}

    /// Component types an attribute may use, as bit flags (glTF 2.0, 3.7.2.1, and the
    /// KHR_mesh_quantization table; core/io/gltf_attribute_types.hpp says which for which use).
    enum ComponentType : uint32_t {
        kFloat = 1u << 0,
        kUByteNormalized = 1u << 1,
        kUShortNormalized = 1u << 2,
        kByteNormalized = 1u << 3,
        kShortNormalized = 1u << 4,
        kUByte = 1u << 5,
        kUShort = 1u << 6,
        kByte = 1u << 7,
        kShort = 1u << 8,
    };

    /// The accessor's elements as `components` floats each (count * components values),
    /// normalised integers mapped as glTF 2.0, 3.11 says. `allowed` is a mask of
    /// ComponentType; `semantic` names the use in error messages ("POSITION", "TEXCOORD_0").
    /// `allowedByQuantization`, when the file does not use KHR_mesh_quantization, is what
    /// the extension would add: a type only it allows is refused naming the extension.
    std::vector<float> readFloats(int accessor, int components, uint32_t allowed,
                                  const char* semantic, uint32_t allowedByQuantization = 0) const;
    /// The number of components of the accessor's type (VEC3: 3), after checking that it
    /// exists.
    size_t components(int accessor, const char* semantic) const;
    /// A SCALAR accessor of unsigned byte, short or int, as 32-bit indices.
    std::vector<uint32_t> readIndices(int accessor) const;
    /// Elements in the accessor (after checking that it exists).
    size_t count(int accessor, const char* semantic) const;

    /// Throws Error(FileLoc{path}, message).
    [[noreturn]] void fail(const std::string& message) const;

  private:
    const tinygltf::Accessor& accessorAt(int index, const char* semantic) const;
    // Start of element 0 inside bufferView `view` at `offset`, after checking that `count`
    // elements of `elementSize` bytes with the view's stride (or tightly packed when
    // !useStride) fit into the view and the view into its buffer. Sets `stride`.
    const unsigned char* locate(const std::string& what, int view, size_t offset, size_t count,
                                size_t elementSize, bool useStride, size_t& stride) const;
    // The accessor's values, normalised where it says so, base data then sparse substitutions
    // (T is float or uint32_t; defined and instantiated in the .cpp only).
    template <typename T>
    std::vector<T> readElements(const std::string& what, const tinygltf::Accessor& a,
                                size_t components) const;

    std::string m_path;
    const tinygltf::Model& m_model;
};

}  // namespace svogi
