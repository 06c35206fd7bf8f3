#include "core/io/load_gltf_accessor.hpp"

#include "core/error.hpp"
#include "core/printable_text.hpp"

#include <algorithm>
#include <cstring>

namespace svogi {

namespace {

// Accessors without a bufferView are all zeros (and perhaps sparse): their count is not
// bounded by any data, so it is bounded here.
constexpr size_t kMaxZeroAccessorCount = size_t{1} << 26;

size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        case TINYGLTF_COMPONENT_TYPE_DOUBLE:
            return 8;
        default:
            return 0;
    }
}

size_t componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT2:
            return 4;
        case TINYGLTF_TYPE_MAT3:
            return 9;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 0;
    }
}

template <typename S>
S loadAs(const unsigned char* p) {
    S v;
    std::memcpy(&v, p, sizeof(S));
    return v;
}

// glTF 2.0, 3.11 (animation) and 3.7.2.1: the normalised integer to float mappings.
double decodeComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double v = loadAs<int8_t>(p);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double v = loadAs<uint8_t>(p);
            return normalized ? v / 255.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double v = loadAs<int16_t>(p);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double v = loadAs<uint16_t>(p);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return loadAs<uint32_t>(p);
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return loadAs<float>(p);
        default:
            return 0.0;
    }
}

// The ComponentType flag of a component type and normalisation (0 for a type no attribute
// may use: int, double, an unknown number, or a normalised float).
uint32_t componentTypeFlag(int componentType, bool normalized) {
    using R = GltfAccessorReader;
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return normalized ? 0u : R::kFloat;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? R::kUByteNormalized : R::kUByte;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return normalized ? R::kUShortNormalized : R::kUShort;
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return normalized ? R::kByteNormalized : R::kByte;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return normalized ? R::kShortNormalized : R::kShort;
        default:
            return 0u;
    }
}

std::string componentTypeName(int componentType, bool normalized) {
    const char* name = nullptr;
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            name = "byte";
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            name = "unsigned byte";
            break;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            name = "short";
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            name = "unsigned short";
            break;
        case TINYGLTF_COMPONENT_TYPE_INT:
            name = "int";
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            name = "unsigned int";
            break;
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            name = "float";
            break;
        case TINYGLTF_COMPONENT_TYPE_DOUBLE:
            name = "double";
            break;
        default:
            break;
    }
    const std::string text = name != nullptr ? fmt::format("{} ({})", componentType, name)
                                             : std::to_string(componentType);
    return normalized ? text + " normalized" : text;
}

}  // namespace

void GltfAccessorReader::fail(const std::string& message) const {
    // Messages quote names from the file: no control bytes, and no name of megabytes.
    constexpr size_t kMaxMessage = 1000;
    throw Error(FileLoc{m_path}, printableText(message, kMaxMessage));
}

const tinygltf::Accessor& GltfAccessorReader::accessorAt(int index, const char* semantic) const {
    if (index < 0 || static_cast<size_t>(index) >= m_model.accessors.size())
        fail(fmt::format("{} accessor {} does not exist ({} accessors)", semantic, index,
                         m_model.accessors.size()));
    return m_model.accessors[static_cast<size_t>(index)];
}

size_t GltfAccessorReader::count(int accessor, const char* semantic) const {
    return accessorAt(accessor, semantic).count;
}

const unsigned char* GltfAccessorReader::locate(const std::string& what, int view, size_t offset,
                                                size_t count, size_t elementSize, bool useStride,
                                                size_t& stride) const {
    if (view < 0 || static_cast<size_t>(view) >= m_model.bufferViews.size())
        fail(fmt::format("{}: bufferView {} does not exist", what, view));
    const tinygltf::BufferView& bv = m_model.bufferViews[static_cast<size_t>(view)];
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= m_model.buffers.size())
        fail(fmt::format("{}: bufferView {} refers to buffer {}, which does not exist", what, view,
                         bv.buffer));
    const std::vector<unsigned char>& data = m_model.buffers[static_cast<size_t>(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
        fail(
            fmt::format("{}: bufferView {} (offset {}, length {}) is out of bounds of buffer {} "
                        "({} bytes)",
                        what, view, bv.byteOffset, bv.byteLength, bv.buffer, data.size()));
    stride = useStride && bv.byteStride != 0 ? bv.byteStride : elementSize;
    if (stride < elementSize)
        fail(fmt::format("{}: byteStride {} of bufferView {} is smaller than an element ({} bytes)",
                         what, stride, view, elementSize));
    // Overflow-free form of offset + stride * (count - 1) + elementSize <= byteLength.
    if (count > 0 && (offset > bv.byteLength || elementSize > bv.byteLength - offset ||
                      count - 1 > (bv.byteLength - offset - elementSize) / stride))
        fail(
            fmt::format("{}: {} elements of {} bytes at offset {} with stride {} are out of "
                        "bounds of bufferView {} ({} bytes)",
                        what, count, elementSize, offset, stride, view, bv.byteLength));
    return data.data() + bv.byteOffset + offset;
}

template <typename T>
std::vector<T> GltfAccessorReader::readElements(const std::string& what,
                                                const tinygltf::Accessor& a,
                                                size_t components) const {
    const size_t csize = componentSize(a.componentType);
    const size_t elementSize = csize * components;
    std::vector<T> out;
    if (a.bufferView >= 0) {
        size_t stride = 0;
        const unsigned char* base =
            locate(what, a.bufferView, a.byteOffset, a.count, elementSize, true, stride);
        out.resize(a.count * components);
        for (size_t e = 0; e < a.count; ++e)
            for (size_t c = 0; c < components; ++c)
                out[e * components + c] = static_cast<T>(
                    decodeComponent(base + e * stride + c * csize, a.componentType, a.normalized));
    } else {
        if (a.count > kMaxZeroAccessorCount)
            fail(fmt::format("{}: {} elements without a bufferView are too many", what, a.count));
        out.assign(a.count * components, T{});
    }
    if (!a.sparse.isSparse)
        return out;

    // Sparse substitution (glTF 2.0, 3.6.2.3): count pairs of (index, element).
    const auto& sp = a.sparse;
    if (sp.count < 0 || static_cast<size_t>(sp.count) > a.count || sp.indices.byteOffset < 0 ||
        sp.values.byteOffset < 0)
        fail(fmt::format("{}: malformed sparse storage (count {})", what, sp.count));
    const size_t n = static_cast<size_t>(sp.count);
    const int itype = sp.indices.componentType;
    if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(fmt::format("{}: sparse indices have component type {}, not an unsigned integer", what,
                         itype));
    size_t istride = 0, vstride = 0;
    const unsigned char* indices =
        locate(what + " sparse indices", sp.indices.bufferView,
               static_cast<size_t>(sp.indices.byteOffset), n, componentSize(itype), false, istride);
    const unsigned char* values =
        locate(what + " sparse values", sp.values.bufferView,
               static_cast<size_t>(sp.values.byteOffset), n, elementSize, false, vstride);
    for (size_t k = 0; k < n; ++k) {
        const double target = decodeComponent(indices + k * istride, itype, false);
        if (target >= static_cast<double>(a.count))
            fail(fmt::format("{}: sparse index {} is out of range ({} elements)", what, target,
                             a.count));
        const size_t e = static_cast<size_t>(target);
        for (size_t c = 0; c < components; ++c)
            out[e * components + c] = static_cast<T>(
                decodeComponent(values + k * vstride + c * csize, a.componentType, a.normalized));
    }
    return out;
}

size_t GltfAccessorReader::components(int accessor, const char* semantic) const {
    return componentCount(accessorAt(accessor, semantic).type);
}

std::vector<float> GltfAccessorReader::readFloats(int accessor, int components, uint32_t allowed,
                                                  const char* semantic,
                                                  uint32_t allowedByQuantization) const {
    const tinygltf::Accessor& a = accessorAt(accessor, semantic);
    const std::string what = fmt::format("accessor {} ({})", accessor, semantic);
    if (componentCount(a.type) != static_cast<size_t>(components))
        fail(fmt::format(
            "{}: type must be {}", what,
            components == 1 ? std::string("SCALAR") : fmt::format("VEC{}", components)));
    const uint32_t type = componentTypeFlag(a.componentType, a.normalized);
    if ((type & allowed) == 0) {
        const std::string name = componentTypeName(a.componentType, a.normalized);
        if ((type & allowedByQuantization) != 0)
            fail(
                fmt::format("{}: component type {} needs the extension KHR_mesh_quantization, "
                            "which the file does not list in extensionsUsed",
                            what, name));
        fail(fmt::format("{}: component type {} is not allowed here", what, name));
    }
    return readElements<float>(what, a, static_cast<size_t>(components));
}

std::vector<uint32_t> GltfAccessorReader::readIndices(int accessor) const {
    const tinygltf::Accessor& a = accessorAt(accessor, "indices");
    const std::string what = fmt::format("accessor {} (indices)", accessor);
    if (a.type != TINYGLTF_TYPE_SCALAR || a.normalized)
        fail(fmt::format("{}: type must be SCALAR, not normalized", what));
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(fmt::format("{}: component type {} is not an unsigned byte, short or int", what,
                         a.componentType));
    return readElements<uint32_t>(what, a, 1);
}

}  // namespace svogi
