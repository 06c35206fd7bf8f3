#include "gpu/platform/gl_objects.hpp"
#include "core/byte_units.hpp"
#include "gpu/platform/storage_reach.hpp"

#include "core/error.hpp"

#include <fmt/format.h>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <atomic>
#include <limits>

namespace svogi {

namespace detail {

void DeleteBuffer::operator()(GLuint id) const {
    glDeleteBuffers(1, &id);
}
void DeleteTexture::operator()(GLuint id) const {
    glDeleteTextures(1, &id);
}
void DeleteFramebuffer::operator()(GLuint id) const {
    glDeleteFramebuffers(1, &id);
}
void DeleteQuery::operator()(GLuint id) const {
    glDeleteQueries(1, &id);
}
void DeleteSampler::operator()(GLuint id) const {
    glDeleteSamplers(1, &id);
}
void DeleteVertexArray::operator()(GLuint id) const {
    glDeleteVertexArrays(1, &id);
}

namespace {

struct MemoryCounters {
    std::atomic<std::size_t> bytes[2] = {0, 0};
    std::atomic<std::size_t> count[2] = {0, 0};
};

MemoryCounters& counters() {
    static MemoryCounters c;
    return c;
}

}  // namespace

MemoryCharge::MemoryCharge(MemoryKind kind, std::size_t bytes) : m_kind(kind), m_bytes(bytes) {
    const auto k = static_cast<std::size_t>(kind);
    counters().bytes[k] += bytes;
    ++counters().count[k];
}

MemoryCharge& MemoryCharge::operator=(MemoryCharge&& other) noexcept {
    if (this != &other) {
        release();
        m_kind = other.m_kind;
        m_bytes = std::exchange(other.m_bytes, 0);
    }
    return *this;
}

MemoryCharge::~MemoryCharge() {
    release();
}

void MemoryCharge::release() {
    if (m_bytes != 0) {
        const auto k = static_cast<std::size_t>(m_kind);
        counters().bytes[k] -= m_bytes;
        --counters().count[k];
        m_bytes = 0;
    }
}

}  // namespace detail

GpuMemoryTotals gpuMemoryTotals() {
    auto& c = detail::counters();
    return {c.bytes[0].load(), c.bytes[1].load(), c.count[0].load(), c.count[1].load()};
}

void setObjectLabel(GLenum identifier, GLuint id, const std::string& label) {
    if (label.empty()) {
        return;
    }
    GLint maxLength = 256;  // The minimum every implementation supports.
    glGetIntegerv(GL_MAX_LABEL_LENGTH, &maxLength);
    const auto length =
        static_cast<GLsizei>(std::min<std::size_t>(label.size(), std::size_t(maxLength - 1)));
    glObjectLabel(identifier, id, length, label.c_str());
}

namespace {

struct FormatInfo {
    GLenum format;
    std::size_t bytes;
    const char* name;
    bool integer;
    bool depth;  // Depth and/or stencil.
};

// clang-format off
constexpr FormatInfo kFormats[] = {
    {GL_R8, 1, "GL_R8", false, false},
    {GL_R8_SNORM, 1, "GL_R8_SNORM", false, false},
    {GL_R16, 2, "GL_R16", false, false},
    {GL_R16F, 2, "GL_R16F", false, false},
    {GL_R32F, 4, "GL_R32F", false, false},
    {GL_R8I, 1, "GL_R8I", true, false},
    {GL_R8UI, 1, "GL_R8UI", true, false},
    {GL_R16I, 2, "GL_R16I", true, false},
    {GL_R16UI, 2, "GL_R16UI", true, false},
    {GL_R32I, 4, "GL_R32I", true, false},
    {GL_R32UI, 4, "GL_R32UI", true, false},
    {GL_RG8, 2, "GL_RG8", false, false},
    {GL_RG16, 4, "GL_RG16", false, false},
    {GL_RG16F, 4, "GL_RG16F", false, false},
    {GL_RG32F, 8, "GL_RG32F", false, false},
    {GL_RG8UI, 2, "GL_RG8UI", true, false},
    {GL_RG16UI, 4, "GL_RG16UI", true, false},
    {GL_RG32I, 8, "GL_RG32I", true, false},
    {GL_RG32UI, 8, "GL_RG32UI", true, false},
    {GL_RGB8, 3, "GL_RGB8", false, false},
    {GL_RGB16F, 6, "GL_RGB16F", false, false},
    {GL_RGB32F, 12, "GL_RGB32F", false, false},
    {GL_RGBA8, 4, "GL_RGBA8", false, false},
    {GL_RGBA8_SNORM, 4, "GL_RGBA8_SNORM", false, false},
    {GL_SRGB8_ALPHA8, 4, "GL_SRGB8_ALPHA8", false, false},
    {GL_RGBA16, 8, "GL_RGBA16", false, false},
    {GL_RGBA16F, 8, "GL_RGBA16F", false, false},
    {GL_RGBA32F, 16, "GL_RGBA32F", false, false},
    {GL_RGBA8I, 4, "GL_RGBA8I", true, false},
    {GL_RGBA8UI, 4, "GL_RGBA8UI", true, false},
    {GL_RGBA16UI, 8, "GL_RGBA16UI", true, false},
    {GL_RGBA32I, 16, "GL_RGBA32I", true, false},
    {GL_RGBA32UI, 16, "GL_RGBA32UI", true, false},
    {GL_RGB10_A2, 4, "GL_RGB10_A2", false, false},
    {GL_RGB10_A2UI, 4, "GL_RGB10_A2UI", true, false},
    {GL_R11F_G11F_B10F, 4, "GL_R11F_G11F_B10F", false, false},
    {GL_RGB9_E5, 4, "GL_RGB9_E5", false, false},
    {GL_DEPTH_COMPONENT16, 2, "GL_DEPTH_COMPONENT16", false, true},
    {GL_DEPTH_COMPONENT24, 4, "GL_DEPTH_COMPONENT24", false, true},  // Stored in 32 bits.
    {GL_DEPTH_COMPONENT32F, 4, "GL_DEPTH_COMPONENT32F", false, true},
    {GL_DEPTH24_STENCIL8, 4, "GL_DEPTH24_STENCIL8", false, true},
    {GL_DEPTH32F_STENCIL8, 8, "GL_DEPTH32F_STENCIL8", false, true},  // Padded to 64 bits.
    {GL_STENCIL_INDEX8, 1, "GL_STENCIL_INDEX8", true, true},
};
// clang-format on

const FormatInfo& formatInfo(GLenum internalFormat) {
    for (const FormatInfo& info : kFormats) {
        if (info.format == internalFormat) {
            return info;
        }
    }
    throw Error(
        fmt::format("texture format 0x{:04x} is not in svogi's format table "
                    "(gpu/platform/gl_objects.cpp kFormats): add it there",
                    internalFormat));
}

int fullMipChain(int width, int height, int depth) {
    int largest = std::max({width, height, depth});
    int levels = 1;
    while (largest > 1) {
        largest /= 2;
        ++levels;
    }
    return levels;
}

std::size_t boxPixels(glm::ivec3 size) {
    return std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z);
}

GLsizei checkedGlSize(std::size_t bytes, const std::string& what) {
    SVOGI_CHECK(bytes <= std::size_t(std::numeric_limits<GLsizei>::max()),
                "{}: {} bytes do not fit one GL transfer", what, bytes);
    return static_cast<GLsizei>(bytes);
}

}  // namespace

std::size_t texelBytes(GLenum internalFormat) {
    return formatInfo(internalFormat).bytes;
}

std::string formatName(GLenum internalFormat) {
    for (const FormatInfo& info : kFormats) {
        if (info.format == internalFormat) {
            return info.name;
        }
    }
    return fmt::format("0x{:04x}", internalFormat);
}

std::size_t pixelBytes(GLenum pixelFormat, GLenum pixelType) {
    switch (pixelType) {  // Packed types hold the whole pixel.
        case GL_UNSIGNED_INT_2_10_10_10_REV:
        case GL_UNSIGNED_INT_10F_11F_11F_REV:
        case GL_UNSIGNED_INT_5_9_9_9_REV:
        case GL_UNSIGNED_INT_24_8:
        case GL_UNSIGNED_INT_8_8_8_8:
        case GL_UNSIGNED_INT_8_8_8_8_REV:
            return 4;
        case GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
            return 8;
        case GL_UNSIGNED_SHORT_5_6_5:
        case GL_UNSIGNED_SHORT_4_4_4_4:
        case GL_UNSIGNED_SHORT_5_5_5_1:
            return 2;
        default:
            break;
    }
    std::size_t components = 0;
    switch (pixelFormat) {
        case GL_RED:
        case GL_RED_INTEGER:
        case GL_GREEN:
        case GL_BLUE:
        case GL_DEPTH_COMPONENT:
        case GL_STENCIL_INDEX:
            components = 1;
            break;
        case GL_RG:
        case GL_RG_INTEGER:
            components = 2;
            break;
        case GL_RGB:
        case GL_BGR:
        case GL_RGB_INTEGER:
        case GL_BGR_INTEGER:
            components = 3;
            break;
        case GL_RGBA:
        case GL_BGRA:
        case GL_RGBA_INTEGER:
        case GL_BGRA_INTEGER:
            components = 4;
            break;
        default:
            throw Error(fmt::format("unknown pixel format 0x{:04x}", pixelFormat));
    }
    switch (pixelType) {
        case GL_UNSIGNED_BYTE:
        case GL_BYTE:
            return components;
        case GL_UNSIGNED_SHORT:
        case GL_SHORT:
        case GL_HALF_FLOAT:
            return 2 * components;
        case GL_UNSIGNED_INT:
        case GL_INT:
        case GL_FLOAT:
            return 4 * components;
        default:
            throw Error(fmt::format("unknown pixel type 0x{:04x}", pixelType));
    }
}

// ---------------------------------------------------------------------------------------------

GlBuffer::GlBuffer(const GlBufferDesc& desc) : m_flags(desc.flags), m_label(desc.label) {
    SVOGI_CHECK(desc.size > 0, "buffer '{}': size must be > 0", desc.label);
    SVOGI_CHECK(desc.data.empty() || desc.data.size() == desc.size,
                "buffer '{}': initial data has {} bytes, the buffer {}", desc.label,
                desc.data.size(), desc.size);
    GLuint id = 0;
    glCreateBuffers(1, &id);
    m_name = detail::UniqueName<detail::DeleteBuffer>(id);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(desc.size),
                         desc.data.empty() ? nullptr : desc.data.data(), desc.flags);
    // A storage the device refused (GL_OUT_OF_MEMORY) leaves the buffer mutable and empty.
    GLint immutable = GL_FALSE;
    glGetNamedBufferParameteriv(id, GL_BUFFER_IMMUTABLE_STORAGE, &immutable);
    SVOGI_CHECK(immutable == GL_TRUE,
                "buffer '{}': the device could not allocate its {} bytes ({:.1f} MiB); use a "
                "coarser grid or a smaller scene",
                desc.label, desc.size, mebibytes(desc.size));
    setObjectLabel(GL_BUFFER, id, desc.label);
    m_memory = detail::MemoryCharge(detail::MemoryKind::Buffer, desc.size);
}

void GlBuffer::upload(std::span<const std::byte> data, std::size_t offset) {
    SVOGI_CHECK(id() != 0, "upload to an empty buffer handle");
    SVOGI_CHECK((m_flags & GL_DYNAMIC_STORAGE_BIT) != 0,
                "buffer '{}' was made without GL_DYNAMIC_STORAGE_BIT: it cannot be uploaded to",
                m_label);
    SVOGI_CHECK(offset + data.size() <= size(),
                "buffer '{}': upload of {} bytes at {} overruns its {} bytes", m_label, data.size(),
                offset, size());
    if (data.empty()) {
        return;
    }
    glNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(data.size()),
                         data.data());
}

std::vector<std::byte> GlBuffer::download(std::size_t offset, std::size_t bytes) const {
    SVOGI_CHECK(id() != 0, "download from an empty buffer handle");
    SVOGI_CHECK(offset <= size(), "buffer '{}': download offset {} beyond its {} bytes", m_label,
                offset, size());
    const std::size_t n = bytes == static_cast<std::size_t>(-1) ? size() - offset : bytes;
    SVOGI_CHECK(offset + n <= size(), "buffer '{}': download of {} bytes at {} overruns its {}",
                m_label, n, offset, size());
    std::vector<std::byte> data(n);
    if (n > 0) {
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glGetNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(n),
                                data.data());
    }
    return data;
}

void GlBuffer::clearToZero() {
    fillUint32(0);
}

void GlBuffer::fillUint32(std::uint32_t value) {
    SVOGI_CHECK(id() != 0, "clear of an empty buffer handle");
    SVOGI_CHECK(size() % 4 == 0, "buffer '{}': {} bytes is not a whole number of 32-bit words",
                m_label, size());
    glClearNamedBufferData(id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &value);
}

void GlBuffer::bindBase(GLenum target, GLuint index) const {
    // A storage binding past the advertised block limit only where the device addresses it
    // whole (storage_reach.hpp): never a silently clamped buffer.
    if (target == GL_SHADER_STORAGE_BUFFER && size() > kGuaranteedStorageBlockBytes)
        requireStorageReach(size(), fmt::format("'{}', bound as one shader storage block", m_label),
                            "use a coarser grid or a smaller scene");
    glBindBufferBase(target, index, id());
}

// ---------------------------------------------------------------------------------------------

GlTexture::GlTexture(const GlTextureDesc& desc) : m_desc(desc) {
    const FormatInfo& info = formatInfo(desc.format);
    SVOGI_CHECK(desc.width > 0 && desc.height > 0 && desc.depth > 0,
                "texture '{}': size {}x{}x{} must be positive", desc.label, desc.width, desc.height,
                desc.depth);
    const bool is3d = desc.target == GL_TEXTURE_3D;
    const bool isArray = desc.target == GL_TEXTURE_2D_ARRAY;
    const bool isCube = desc.target == GL_TEXTURE_CUBE_MAP;
    const bool isMultisample = desc.target == GL_TEXTURE_2D_MULTISAMPLE;
    SVOGI_CHECK(is3d || isArray || isCube || isMultisample || desc.target == GL_TEXTURE_2D,
                "texture '{}': unsupported target 0x{:04x}", desc.label, desc.target);
    SVOGI_CHECK(is3d || isArray || desc.depth == 1,
                "texture '{}': depth {} given for a 2D or cube target", desc.label, desc.depth);
    SVOGI_CHECK(!isCube || desc.width == desc.height, "cube map '{}': faces must be square",
                desc.label);
    if (isMultisample) {
        SVOGI_CHECK(desc.samples > 0 && desc.levels <= 1,
                    "multisample texture '{}': needs samples > 0 and one level", desc.label);
        m_desc.levels = 1;
    }
    const int maxLevels = fullMipChain(desc.width, desc.height, is3d ? desc.depth : 1);
    if (m_desc.levels == 0) {
        m_desc.levels = maxLevels;
    }
    SVOGI_CHECK(m_desc.levels >= 1 && m_desc.levels <= maxLevels,
                "texture '{}': {} levels, a {}x{}x{} texture has at most {}", desc.label,
                m_desc.levels, desc.width, desc.height, desc.depth, maxLevels);

    GLuint id = 0;
    glCreateTextures(desc.target, 1, &id);
    m_name = detail::UniqueName<detail::DeleteTexture>(id);
    if (is3d || isArray) {
        glTextureStorage3D(id, m_desc.levels, desc.format, desc.width, desc.height, desc.depth);
    } else if (isMultisample) {
        glTextureStorage2DMultisample(id, desc.samples, desc.format, desc.width, desc.height,
                                      GL_TRUE);
    } else {
        glTextureStorage2D(id, m_desc.levels, desc.format, desc.width, desc.height);
    }
    if (!isMultisample) {
        // Integer textures sampled with linear filters are incomplete and read as zero.
        const bool mipmapped = m_desc.levels > 1;
        GLenum minFilter = mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR;
        GLenum magFilter = GL_LINEAR;
        if (info.integer) {
            minFilter = mipmapped ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST;
            magFilter = GL_NEAREST;
        }
        minFilter = desc.minFilter != 0 ? desc.minFilter : minFilter;
        magFilter = desc.magFilter != 0 ? desc.magFilter : magFilter;
        glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
        glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
        glTextureParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(desc.wrap));
        glTextureParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(desc.wrap));
        glTextureParameteri(id, GL_TEXTURE_WRAP_R, static_cast<GLint>(desc.wrap));
    }
    setObjectLabel(GL_TEXTURE, id, desc.label);

    std::size_t bytes = 0;
    for (int level = 0; level < m_desc.levels; ++level) {
        bytes += boxPixels(levelSize(level)) * info.bytes;
    }
    if (isMultisample) {
        bytes *= std::size_t(desc.samples);
    }
    // A storage the device refused (GL_OUT_OF_MEMORY: llvmpipe refuses a texture of 4 GB) leaves
    // the texture mutable and empty: never a silently black volume.
    GLint immutable = GL_FALSE;
    glGetTextureParameteriv(id, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    SVOGI_CHECK(immutable == GL_TRUE,
                "texture '{}': the device could not allocate its {}x{}x{} texels ({} bytes, {:.1f} "
                "MiB); use a coarser grid or a smaller scene",
                desc.label, desc.width, desc.height, desc.depth, bytes, mebibytes(bytes));
    m_memory = detail::MemoryCharge(detail::MemoryKind::Texture, bytes);
}

glm::ivec3 GlTexture::levelSize(int level) const {
    SVOGI_CHECK(level >= 0 && level < m_desc.levels, "texture '{}': no level {} (it has {})",
                m_desc.label, level, m_desc.levels);
    const int w = std::max(1, m_desc.width >> level);
    const int h = std::max(1, m_desc.height >> level);
    switch (m_desc.target) {
        case GL_TEXTURE_3D:
            return {w, h, std::max(1, m_desc.depth >> level)};
        case GL_TEXTURE_2D_ARRAY:
            return {w, h, m_desc.depth};
        case GL_TEXTURE_CUBE_MAP:
            return {w, h, 6};
        default:
            return {w, h, 1};
    }
}

void GlTexture::upload(std::span<const std::byte> data, GLenum pixelFormat, GLenum pixelType,
                       int level) {
    uploadRegion(data, pixelFormat, pixelType, level, glm::ivec3(0), levelSize(level));
}

void GlTexture::uploadRegion(std::span<const std::byte> data, GLenum pixelFormat, GLenum pixelType,
                             int level, glm::ivec3 offset, glm::ivec3 size) {
    SVOGI_CHECK(id() != 0, "upload to an empty texture handle");
    SVOGI_CHECK(m_desc.target != GL_TEXTURE_2D_MULTISAMPLE,
                "texture '{}': a multisample texture cannot be uploaded to", m_desc.label);
    const glm::ivec3 extent = levelSize(level);
    SVOGI_CHECK(glm::all(glm::greaterThanEqual(offset, glm::ivec3(0))) &&
                    glm::all(glm::lessThanEqual(offset + size, extent)),
                "texture '{}': region at ({}, {}, {}) of {}x{}x{} overruns level {} ({}x{}x{})",
                m_desc.label, offset.x, offset.y, offset.z, size.x, size.y, size.z, level, extent.x,
                extent.y, extent.z);
    const std::size_t expected = boxPixels(size) * pixelBytes(pixelFormat, pixelType);
    SVOGI_CHECK(data.size() == expected,
                "texture '{}': upload has {} bytes, level {} region "
                "needs {}",
                m_desc.label, data.size(), level, expected);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // Rows are tightly packed.
    if (m_desc.target == GL_TEXTURE_2D) {
        glTextureSubImage2D(id(), level, offset.x, offset.y, size.x, size.y, pixelFormat, pixelType,
                            data.data());
    } else {
        // 3D, 2D array, and cube maps (faces as layers under DSA).
        glTextureSubImage3D(id(), level, offset.x, offset.y, offset.z, size.x, size.y, size.z,
                            pixelFormat, pixelType, data.data());
    }
}

std::vector<std::byte> GlTexture::download(GLenum pixelFormat, GLenum pixelType, int level) const {
    SVOGI_CHECK(id() != 0, "download from an empty texture handle");
    SVOGI_CHECK(m_desc.target != GL_TEXTURE_2D_MULTISAMPLE,
                "texture '{}': a multisample texture cannot be downloaded", m_desc.label);
    const std::size_t bytes = boxPixels(levelSize(level)) * pixelBytes(pixelFormat, pixelType);
    std::vector<std::byte> data(bytes);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(id(), level, pixelFormat, pixelType,
                      checkedGlSize(bytes, "texture '" + m_desc.label + "'"), data.data());
    return data;
}

void GlTexture::clear(int level, GLenum pixelFormat, GLenum pixelType, const void* pixel) {
    levelSize(level);  // Checks the level.
    glClearTexImage(id(), level, pixelFormat, pixelType, pixel);
}

void GlTexture::generateMipmaps() {
    glGenerateTextureMipmap(id());
}

void GlTexture::bindUnit(GLuint unit) const {
    glBindTextureUnit(unit, id());
}

void GlTexture::bindImage(GLuint unit, int level, GLenum access, GLenum format) const {
    levelSize(level);
    const bool layered = m_desc.target != GL_TEXTURE_2D;
    glBindImageTexture(unit, id(), level, layered ? GL_TRUE : GL_FALSE, 0, access,
                       format != 0 ? format : m_desc.format);
}

GlTexture GlTexture::view(GLenum format, const std::string& label) const {
    SVOGI_CHECK(id() != 0, "view of an empty texture handle ('{}')", label);
    formatInfo(format);  // a format the table knows
    GLuint name = 0;
    glGenTextures(1, &name);  // a view needs a name never bound (glTextureView)
    const int layers = m_desc.target == GL_TEXTURE_2D_ARRAY   ? m_desc.depth
                       : m_desc.target == GL_TEXTURE_CUBE_MAP ? 6
                                                              : 1;  // 3D and 2D: one
    glTextureView(name, m_desc.target, id(), format, 0, static_cast<GLuint>(m_desc.levels), 0,
                  static_cast<GLuint>(layers));
    GlTexture v;
    v.m_name = detail::UniqueName<detail::DeleteTexture>(name);
    v.m_desc = m_desc;
    v.m_desc.format = format;
    v.m_desc.label = label;
    setObjectLabel(GL_TEXTURE, name, label);
    return v;
}

// ---------------------------------------------------------------------------------------------

namespace {

std::string framebufferStatusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_COMPLETE:
            return "GL_FRAMEBUFFER_COMPLETE";
        case GL_FRAMEBUFFER_UNDEFINED:
            return "GL_FRAMEBUFFER_UNDEFINED";
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
            return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
            return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER:
            return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
        case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER:
            return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
        case GL_FRAMEBUFFER_UNSUPPORTED:
            return "GL_FRAMEBUFFER_UNSUPPORTED";
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
            return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
        case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
            return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
        default:
            return fmt::format("framebuffer status 0x{:04x}", status);
    }
}

void attach(GLuint framebuffer, GLenum attachment, const GlTexture& texture, int level, int layer) {
    SVOGI_CHECK(texture.id() != 0, "attaching an empty texture handle");
    texture.levelSize(level);  // Checks the level.
    if (layer >= 0) {
        glNamedFramebufferTextureLayer(framebuffer, attachment, texture.id(), level, layer);
    } else {
        glNamedFramebufferTexture(framebuffer, attachment, texture.id(), level);
    }
}

}  // namespace

GlFramebuffer::GlFramebuffer(const GlFramebufferDesc& desc) : m_label(desc.label) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    m_name = detail::UniqueName<detail::DeleteFramebuffer>(id);
    setObjectLabel(GL_FRAMEBUFFER, id, desc.label);
}

void GlFramebuffer::attachColor(int index, const GlTexture& texture, int level, int layer) {
    SVOGI_CHECK(index >= 0, "framebuffer '{}': colour attachment {}", m_label, index);
    SVOGI_CHECK(!formatInfo(texture.format()).depth,
                "framebuffer '{}': depth texture '{}' attached as colour", m_label,
                texture.label());
    attach(id(), GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index), texture, level, layer);
    if (std::find(m_colorAttachments.begin(), m_colorAttachments.end(), index) ==
        m_colorAttachments.end()) {
        m_colorAttachments.push_back(index);
        std::sort(m_colorAttachments.begin(), m_colorAttachments.end());
    }
    if (m_size == glm::ivec3(0)) {
        m_size = texture.levelSize(level);
    }
    updateDrawBuffers();
}

void GlFramebuffer::attachDepth(const GlTexture& texture, int level, int layer) {
    const GLenum format = texture.format();
    SVOGI_CHECK(formatInfo(format).depth, "framebuffer '{}': '{}' ({}) is not a depth format",
                m_label, texture.label(), formatName(format));
    const GLenum attachment = format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8
                                  ? GL_DEPTH_STENCIL_ATTACHMENT
                              : format == GL_STENCIL_INDEX8 ? GL_STENCIL_ATTACHMENT
                                                            : GL_DEPTH_ATTACHMENT;
    attach(id(), attachment, texture, level, layer);
    if (m_size == glm::ivec3(0)) {
        m_size = texture.levelSize(level);
    }
}

void GlFramebuffer::updateDrawBuffers() {
    std::vector<GLenum> buffers;
    if (!m_colorAttachments.empty()) {
        buffers.assign(std::size_t(m_colorAttachments.back() + 1), GL_NONE);
        for (int index : m_colorAttachments) {
            buffers[std::size_t(index)] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index);
        }
    }
    glNamedFramebufferDrawBuffers(id(), static_cast<GLsizei>(buffers.size()), buffers.data());
}

void GlFramebuffer::checkComplete() const {
    const GLenum status = glCheckNamedFramebufferStatus(id(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        // An attachment whose storage the driver could not allocate is the usual cause of
        // INCOMPLETE_ATTACHMENT for a correct program: say it in plain words too.
        throw Error(fmt::format("framebuffer '{}' is incomplete ({}){}", m_label,
                                framebufferStatusName(status),
                                status == GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
                                    ? ": an attachment has no storage, most likely because the "
                                      "device is out of memory for its size"
                                    : ""));
    }
}

void GlFramebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, id());
    if (m_size.x > 0) {
        glViewport(0, 0, m_size.x, m_size.y);
    }
}

void GlFramebuffer::clearColor(int index, glm::vec4 color) {
    const float rgba[4] = {color.r, color.g, color.b, color.a};
    glClearNamedFramebufferfv(id(), GL_COLOR, index, rgba);
}

void GlFramebuffer::clearDepth(float depth) {
    glClearNamedFramebufferfv(id(), GL_DEPTH, 0, &depth);
}

std::vector<std::byte> GlFramebuffer::readPixels(int index, int x, int y, int width, int height,
                                                 GLenum pixelFormat, GLenum pixelType) const {
    SVOGI_CHECK(width > 0 && height > 0, "framebuffer '{}': read of {}x{} pixels", m_label, width,
                height);
    const std::size_t bytes =
        std::size_t(width) * std::size_t(height) * pixelBytes(pixelFormat, pixelType);
    std::vector<std::byte> data(bytes);
    // Reading has no DSA form: bind for reading, then restore the previous binding.
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glNamedFramebufferReadBuffer(id(), GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, id());
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadnPixels(x, y, width, height, pixelFormat, pixelType,
                  checkedGlSize(bytes, "framebuffer '" + m_label + "'"), data.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
    return data;
}

// ---------------------------------------------------------------------------------------------

GlQuery::GlQuery(const GlQueryDesc& desc) : m_target(desc.target), m_label(desc.label) {
    GLuint id = 0;
    glCreateQueries(desc.target, 1, &id);
    m_name = detail::UniqueName<detail::DeleteQuery>(id);
    setObjectLabel(GL_QUERY, id, desc.label);
}

void GlQuery::begin() {
    SVOGI_CHECK(m_target != GL_TIMESTAMP, "query '{}': a timestamp query has no begin/end",
                m_label);
    glBeginQuery(m_target, id());
}

void GlQuery::end() {
    glEndQuery(m_target);
}

bool GlQuery::resultAvailable() const {
    GLuint available = GL_FALSE;
    glGetQueryObjectuiv(id(), GL_QUERY_RESULT_AVAILABLE, &available);
    return available == GL_TRUE;
}

std::uint64_t GlQuery::result() const {
    GLuint64 value = 0;
    glGetQueryObjectui64v(id(), GL_QUERY_RESULT, &value);
    return value;
}

// ---------------------------------------------------------------------------------------------

GlSampler::GlSampler(const GlSamplerDesc& desc) : m_label(desc.label) {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    m_name = detail::UniqueName<detail::DeleteSampler>(id);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(desc.minFilter));
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(desc.magFilter));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(desc.wrap));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(desc.wrap));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_R, static_cast<GLint>(desc.wrap));
    const float border[4] = {desc.borderColor.r, desc.borderColor.g, desc.borderColor.b,
                             desc.borderColor.a};
    glSamplerParameterfv(id, GL_TEXTURE_BORDER_COLOR, border);
    glSamplerParameteri(id, GL_TEXTURE_COMPARE_MODE, static_cast<GLint>(desc.compareMode));
    glSamplerParameteri(id, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(desc.compareFunc));
    if (desc.maxAnisotropy > 1.0f) {
        glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY_EXT, desc.maxAnisotropy);
    }
    setObjectLabel(GL_SAMPLER, id, desc.label);
}

void GlSampler::bindUnit(GLuint unit) const {
    glBindSampler(unit, id());
}

// ---------------------------------------------------------------------------------------------

GlVertexArray::GlVertexArray(const GlVertexArrayDesc& desc) {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    m_name = detail::UniqueName<detail::DeleteVertexArray>(id);
    setObjectLabel(GL_VERTEX_ARRAY, id, desc.label);
}

void GlVertexArray::bind() const {
    glBindVertexArray(id());
}

GlTexture makePixelImage(const std::string& label, GLenum format, int width, int height) {
    return GlTexture(GlTextureDesc{.label = label,
                                   .target = GL_TEXTURE_2D,
                                   .format = format,
                                   .width = width,
                                   .height = height,
                                   .minFilter = GL_NEAREST,
                                   .magFilter = GL_NEAREST});
}

}  // namespace svogi
