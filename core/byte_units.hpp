#pragma once
// Bytes as the messages and reports say them.

#include <cstdint>

namespace svogi {

/// `bytes` in MiB (2^20 bytes), for messages such as "{:.1f} MiB".
constexpr double mebibytes(std::uint64_t bytes) {
    return static_cast<double>(bytes) / 1048576.0;
}

}  // namespace svogi
