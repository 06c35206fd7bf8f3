#pragma once
// Move-only RAII OpenGL objects (after Fwog's GlBuffer and TextureCreateInfo): each is made from
// a small description struct, uses direct state access only (glCreate*, glNamed*,
// glTexture*), and carries a debug label (glObjectLabel) so that GL debug output and frame
// debuggers name it. Buffers and textures record their size, and the live totals are kept
// per process, so that reports can carry bytes of GPU memory per structure.
//
// Every object must be destroyed while its context is current.

#include "gpu/platform/gl.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace svogi {

namespace detail {

/// Owns one GL object name; Delete is a stateless functor calling glDelete*.
template <typename Delete>
class UniqueName {
  public:
    UniqueName() = default;
    explicit UniqueName(GLuint id) : m_id(id) {}
    UniqueName(UniqueName&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}
    UniqueName& operator=(UniqueName&& other) noexcept {
        if (this != &other) {
            reset();
            m_id = std::exchange(other.m_id, 0);
        }
        return *this;
    }
    UniqueName(const UniqueName&) = delete;
    UniqueName& operator=(const UniqueName&) = delete;
    ~UniqueName() { reset(); }

    GLuint get() const { return m_id; }
    void reset() {
        if (m_id != 0) {
            Delete{}(m_id);
            m_id = 0;
        }
    }

  private:
    GLuint m_id = 0;
};

struct DeleteBuffer {
    void operator()(GLuint id) const;
};
struct DeleteTexture {
    void operator()(GLuint id) const;
};
struct DeleteFramebuffer {
    void operator()(GLuint id) const;
};
struct DeleteQuery {
    void operator()(GLuint id) const;
};
struct DeleteSampler {
    void operator()(GLuint id) const;
};
struct DeleteVertexArray {
    void operator()(GLuint id) const;
};

enum class MemoryKind { Buffer, Texture };

/// A share of the process-wide GPU memory totals; moves with its object.
class MemoryCharge {
  public:
    MemoryCharge() = default;
    MemoryCharge(MemoryKind kind, std::size_t bytes);
    MemoryCharge(MemoryCharge&& other) noexcept
        : m_kind(other.m_kind), m_bytes(std::exchange(other.m_bytes, 0)) {}
    MemoryCharge& operator=(MemoryCharge&& other) noexcept;
    MemoryCharge(const MemoryCharge&) = delete;
    MemoryCharge& operator=(const MemoryCharge&) = delete;
    ~MemoryCharge();
    std::size_t bytes() const { return m_bytes; }

  private:
    void release();
    MemoryKind m_kind = MemoryKind::Buffer;
    std::size_t m_bytes = 0;
};

}  // namespace detail

/// Live buffers and textures made through these classes, and their bytes.
struct GpuMemoryTotals {
    std::size_t bufferBytes = 0;
    std::size_t textureBytes = 0;
    std::size_t buffers = 0;
    std::size_t textures = 0;
};

/// The current totals over all contexts.
GpuMemoryTotals gpuMemoryTotals();

/// Applies a debug label (truncated to GL_MAX_LABEL_LENGTH). identifier: GL_BUFFER, ...
void setObjectLabel(GLenum identifier, GLuint id, const std::string& label);

/// Size in bytes of one texel of a sized internal format as stored (nominal: drivers may pad),
/// e.g. 4 for GL_RGBA8. Throws svogi::Error for a format it does not know.
std::size_t texelBytes(GLenum internalFormat);

/// Size in bytes of one pixel in client memory for glTexSubImage/glGetTextureImage.
std::size_t pixelBytes(GLenum pixelFormat, GLenum pixelType);

/// "GL_RGBA8" etc., for messages.
std::string formatName(GLenum internalFormat);

// ---------------------------------------------------------------------------------------------

/// A buffer with immutable storage (glNamedBufferStorage).
struct GlBufferDesc {
    std::string label;
    std::size_t size = 0;  ///< Bytes; must be > 0.
    /// Storage flags. GL_DYNAMIC_STORAGE_BIT is needed by upload().
    GLbitfield flags = GL_DYNAMIC_STORAGE_BIT;
    /// Initial contents: empty (undefined contents) or exactly size bytes.
    std::span<const std::byte> data = {};
};

class GlBuffer {
  public:
    /// An empty handle (id() == 0).
    GlBuffer() = default;
    explicit GlBuffer(const GlBufferDesc& desc);

    /// A buffer holding `values`, sized to fit them.
    template <typename T>
    static GlBuffer fromValues(std::string label, std::span<const T> values,
                               GLbitfield flags = GL_DYNAMIC_STORAGE_BIT) {
        static_assert(std::is_trivially_copyable_v<T>);
        return GlBuffer(
            GlBufferDesc{std::move(label), values.size_bytes(), flags, std::as_bytes(values)});
    }

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    /// Size in bytes (0 for an empty or moved-from handle).
    std::size_t size() const { return m_memory.bytes(); }
    GLbitfield flags() const { return m_flags; }
    const std::string& label() const { return m_label; }

    /// Writes data at offset (glNamedBufferSubData). Needs GL_DYNAMIC_STORAGE_BIT.
    void upload(std::span<const std::byte> data, std::size_t offset = 0);
    template <typename T>
    void uploadValues(std::span<const T> values, std::size_t firstElement = 0) {
        static_assert(std::is_trivially_copyable_v<T>);
        upload(std::as_bytes(values), firstElement * sizeof(T));
    }

    /// Reads `size` bytes from offset (all of the rest when size is npos). Issues
    /// glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT) first, so shader writes are seen; it
    /// waits for the GPU, so it is for tests, tools and the end of a run, not per frame.
    std::vector<std::byte> download(std::size_t offset = 0,
                                    std::size_t size = static_cast<std::size_t>(-1)) const;
    template <typename T>
    std::vector<T> downloadValues(std::size_t firstElement = 0,
                                  std::size_t count = static_cast<std::size_t>(-1)) const {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::size_t offset = firstElement * sizeof(T);
        const std::size_t available = offset <= size() ? (size() - offset) / sizeof(T) : 0;
        const std::size_t n = count == static_cast<std::size_t>(-1) ? available : count;
        std::vector<T> values(n);
        const std::vector<std::byte> bytes = download(offset, n * sizeof(T));
        if (!bytes.empty())  // memcpy from an empty vector's null data() is undefined
            std::memcpy(values.data(), bytes.data(), bytes.size());
        return values;
    }

    /// Sets every byte to zero (glClearNamedBufferData).
    void clearToZero();
    /// Fills the buffer with one 32-bit value repeated.
    void fillUint32(std::uint32_t value);

    /// glBindBufferBase, e.g. (GL_SHADER_STORAGE_BUFFER, binding).
    void bindBase(GLenum target, GLuint index) const;

  private:
    detail::UniqueName<detail::DeleteBuffer> m_name;
    detail::MemoryCharge m_memory;
    GLbitfield m_flags = 0;
    std::string m_label;
};

// ---------------------------------------------------------------------------------------------

/// A texture with immutable storage (glTextureStorage*).
struct GlTextureDesc {
    std::string label;
    /// GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_2D_ARRAY or
    /// GL_TEXTURE_2D_MULTISAMPLE.
    GLenum target = GL_TEXTURE_2D;
    GLenum format = GL_RGBA8;  ///< Sized internal format.
    int width = 1;
    int height = 1;
    int depth = 1;    ///< 3D: depth; 2D array: layers; others: 1 (a cube map has 6 faces).
    int levels = 1;   ///< Mip levels; 0: the full chain down to 1x1(x1).
    int samples = 0;  ///< GL_TEXTURE_2D_MULTISAMPLE only.
    /// Sampling state (not for multisample textures); 0 picks: GL_LINEAR (mipmapped when
    /// levels > 1) and GL_NEAREST for integer formats, which cannot be filtered.
    GLenum minFilter = 0;
    GLenum magFilter = 0;
    GLenum wrap = GL_CLAMP_TO_EDGE;  ///< For s, t and r.
};

class GlTexture {
  public:
    /// An empty handle (id() == 0).
    GlTexture() = default;
    explicit GlTexture(const GlTextureDesc& desc);

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    const GlTextureDesc& desc() const { return m_desc; }
    GLenum target() const { return m_desc.target; }
    GLenum format() const { return m_desc.format; }
    /// Number of mip levels (the full chain resolved).
    int levels() const { return m_desc.levels; }
    /// Texels of a level as (width, height, depth or layers; 6 for a cube map).
    glm::ivec3 levelSize(int level) const;
    /// Bytes of storage, all levels (0 for an empty or moved-from handle).
    std::size_t bytes() const { return m_memory.bytes(); }
    const std::string& label() const { return m_desc.label; }

    /// Writes a whole level; data must hold exactly its pixels in (pixelFormat, pixelType),
    /// rows tightly packed (cube maps: faces +x, -x, +y, -y, +z, -z in turn).
    void upload(std::span<const std::byte> data, GLenum pixelFormat, GLenum pixelType,
                int level = 0);
    /// Writes a box of a level (y, z: rows, layers or faces).
    void uploadRegion(std::span<const std::byte> data, GLenum pixelFormat, GLenum pixelType,
                      int level, glm::ivec3 offset, glm::ivec3 size);
    template <typename T>
    void uploadValues(std::span<const T> values, GLenum pixelFormat, GLenum pixelType,
                      int level = 0) {
        upload(std::as_bytes(values), pixelFormat, pixelType, level);
    }

    /// Reads a whole level (glGetTextureImage), after a texture-update barrier.
    std::vector<std::byte> download(GLenum pixelFormat, GLenum pixelType, int level = 0) const;
    template <typename T>
    std::vector<T> downloadValues(GLenum pixelFormat, GLenum pixelType, int level = 0) const {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::vector<std::byte> bytes = download(pixelFormat, pixelType, level);
        std::vector<T> values(bytes.size() / sizeof(T));
        std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
        return values;
    }

    /// Sets a level to one value given as one pixel in (pixelFormat, pixelType); null data
    /// clears to zero (glClearTexImage).
    void clear(int level, GLenum pixelFormat, GLenum pixelType, const void* pixel = nullptr);
    /// glGenerateTextureMipmap.
    void generateMipmaps();
    /// glBindTextureUnit.
    void bindUnit(GLuint unit) const;
    /// glBindImageTexture of one level, all layers; format 0 uses the texture's format.
    void bindImage(GLuint unit, int level, GLenum access, GLenum format = 0) const;

    /// A view of this texture's storage, all levels and layers, in `format`, a format of the
    /// same view class (glTextureView: e.g. GL_R32UI of GL_RGB9_E5, which image units cannot
    /// take). It owns only its name: bytes() is 0, and it must not outlive this texture.
    GlTexture view(GLenum format, const std::string& label) const;

  private:
    detail::UniqueName<detail::DeleteTexture> m_name;
    detail::MemoryCharge m_memory;
    GlTextureDesc m_desc;
};

// ---------------------------------------------------------------------------------------------

struct GlFramebufferDesc {
    std::string label;
};

/// A framebuffer object. It does not own its attachments: they must outlive it.
class GlFramebuffer {
  public:
    GlFramebuffer() = default;
    explicit GlFramebuffer(const GlFramebufferDesc& desc);

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    const std::string& label() const { return m_label; }

    /// Attaches a level (and, when layer >= 0, one layer or face) as colour attachment
    /// `index`; the draw buffers become all colour attachments, in index order.
    void attachColor(int index, const GlTexture& texture, int level = 0, int layer = -1);
    /// Attaches a depth, depth-stencil or stencil texture at the matching attachment point.
    void attachDepth(const GlTexture& texture, int level = 0, int layer = -1);
    /// Throws svogi::Error naming the label and the status unless the framebuffer is complete.
    void checkComplete() const;

    /// glBindFramebuffer(GL_FRAMEBUFFER) and a viewport of the first attachment's size.
    void bind() const;
    /// Clears colour attachment `index` with a float colour (glClearNamedFramebufferfv).
    void clearColor(int index, glm::vec4 color);
    /// Clears the depth attachment.
    void clearDepth(float depth = 1.0f);
    /// Reads a rectangle of colour attachment `index` (glReadnPixels), rows bottom-up.
    std::vector<std::byte> readPixels(int index, int x, int y, int width, int height,
                                      GLenum pixelFormat, GLenum pixelType) const;

  private:
    void updateDrawBuffers();

    detail::UniqueName<detail::DeleteFramebuffer> m_name;
    std::string m_label;
    std::vector<int> m_colorAttachments;
    glm::ivec3 m_size{0};
};

// ---------------------------------------------------------------------------------------------

struct GlQueryDesc {
    std::string label;
    /// GL_TIME_ELAPSED, GL_TIMESTAMP, GL_SAMPLES_PASSED, GL_PRIMITIVES_GENERATED, ...
    GLenum target = GL_TIME_ELAPSED;
};

class GlQuery {
  public:
    GlQuery() = default;
    explicit GlQuery(const GlQueryDesc& desc);

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    GLenum target() const { return m_target; }
    const std::string& label() const { return m_label; }

    /// glBeginQuery (not for GL_TIMESTAMP).
    void begin();
    /// glEndQuery.
    void end();
    /// True when result() would not wait (GL_QUERY_RESULT_AVAILABLE).
    bool resultAvailable() const;
    /// The result (nanoseconds for timer queries); waits for the GPU.
    std::uint64_t result() const;

  private:
    detail::UniqueName<detail::DeleteQuery> m_name;
    GLenum m_target = 0;
    std::string m_label;
};

// ---------------------------------------------------------------------------------------------

struct GlSamplerDesc {
    std::string label;
    GLenum minFilter = GL_LINEAR;
    GLenum magFilter = GL_LINEAR;
    GLenum wrap = GL_CLAMP_TO_EDGE;  ///< For s, t and r.
    glm::vec4 borderColor{0.0f};     ///< For GL_CLAMP_TO_BORDER.
    float maxAnisotropy = 1.0f;      ///< > 1 needs GL_EXT_texture_filter_anisotropic.
    GLenum compareMode = GL_NONE;    ///< GL_COMPARE_REF_TO_TEXTURE for shadow maps.
    GLenum compareFunc = GL_LEQUAL;
};

class GlSampler {
  public:
    GlSampler() = default;
    explicit GlSampler(const GlSamplerDesc& desc);

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    const std::string& label() const { return m_label; }
    /// glBindSampler.
    void bindUnit(GLuint unit) const;

  private:
    detail::UniqueName<detail::DeleteSampler> m_name;
    std::string m_label;
};

// ---------------------------------------------------------------------------------------------

struct GlVertexArrayDesc {
    std::string label;
};

/// A vertex array object: core profile draws need one even without attributes (a
/// full-screen triangle from gl_VertexID); attributes are set through DSA on id().
class GlVertexArray {
  public:
    GlVertexArray() = default;
    explicit GlVertexArray(const GlVertexArrayDesc& desc);

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    /// glBindVertexArray.
    void bind() const;

  private:
    detail::UniqueName<detail::DeleteVertexArray> m_name;
};

/// A 2D image of `format`, width x height, one level, nearest filtering: the per-pixel targets
/// of a frame (the G-buffer, the cone tracer's image and gather, the filter's history).
GlTexture makePixelImage(const std::string& label, GLenum format, int width, int height);

}  // namespace svogi
