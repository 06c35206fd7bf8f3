#pragma once
// How large a shader storage binding this device addresses whole.
//
// GL_MAX_SHADER_STORAGE_BLOCK_SIZE bounds a storage block's size. A block whose last member is a
// runtime-sized array takes its size from the bound range, and GL 4.5 does not say what a range
// past the limit does: llvmpipe, which advertises 128 MiB, addresses the whole buffer (the
// octree's buffers at 1024^3 and 2048^3, docs/octree.md), while a driver may clamp it. So a
// binding over the advertised limit is allowed only where a probe has shown that the device
// reaches that far: a compute shader (shaders/storage_reach_probe.comp.glsl) writes a marker
// into the last word of a buffer of that size and the array's length into word 0, and the host
// reads both back through glGetBufferSubData, with no shader in the way; it also loads a word
// the host wrote just before the last and stores it into word 1. The outcome is kept per
// renderer (GL_RENDERER) for the process: the largest size reached, the smallest refused.
//
// No binding may exceed kLargestStorageBinding (2 GiB), whatever the probe: llvmpipe (Mesa
// 22.3.6) stores and atomics work past it, but a load at a byte offset of 2^31 or more crashes
// the process (measured), and a probe cannot test what kills it.

#include <cstdint>
#include <string_view>

namespace svogi {

/// GL 4.5's least GL_MAX_SHADER_STORAGE_BLOCK_SIZE: a binding up to it needs no query (the
/// check on every GlBuffer::bindBase costs nothing for the many small buffers).
inline constexpr std::uint64_t kGuaranteedStorageBlockBytes = std::uint64_t{1} << 27;

/// The most bytes any storage binding may have (see the top of this file).
inline constexpr std::uint64_t kLargestStorageBinding = std::uint64_t{1} << 31;

/// GL_MAX_SHADER_STORAGE_BLOCK_SIZE, in bytes.
std::uint64_t advertisedStorageBlockBytes();

/// Whether a storage binding of `bytes` is addressed whole: at most the advertised limit, or
/// shown by the probe (run at most once per size not yet settled; it allocates `bytes` for the
/// moment it runs). Needs a current GL 4.5 context.
bool storageBindingReaches(std::uint64_t bytes);

/// The probe itself, uncached (tests): whether a binding of `bytes` is addressed whole. It keeps
/// the current program and the storage binding it uses as they were.
bool probeStorageReach(std::uint64_t bytes);

/// The largest binding up to `wanted` bytes that storageBindingReaches: `wanted`, else
/// kLargestStorageBinding, else the advertised limit (for a structure that can be split into
/// bindings of that size).
std::uint64_t storageBindingLimit(std::uint64_t wanted);

/// Throws svogi::Error when storageBindingReaches(bytes) is false: "{what}: {bytes} is over this
/// device's shader storage block limit ... and the device does not address past it; {advice}".
void requireStorageReach(std::uint64_t bytes, std::string_view what, std::string_view advice);

}  // namespace svogi
