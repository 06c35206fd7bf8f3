#include "core/reference/cpu_work_limits.hpp"

#include "core/error.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace svogi {

namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
constexpr std::uint64_t kGiB = std::uint64_t{1} << 30;

double mib(std::uint64_t bytes) {
    return static_cast<double>(bytes) / static_cast<double>(kMiB);
}

}  // namespace

CpuWorkLimits::CpuWorkLimits() : CpuWorkLimits(defaultMemoryBudgetBytes(), 0.0) {}

CpuWorkLimits::CpuWorkLimits(std::uint64_t memoryBudgetBytes, double timeLimitSeconds)
    : m_memoryBudgetBytes(memoryBudgetBytes),
      m_timeLimitSeconds(timeLimitSeconds),
      m_start(std::chrono::steady_clock::now()) {
    SVOGI_CHECK(memoryBudgetBytes > 0, "the CPU memory budget is zero");
    SVOGI_CHECK(std::isfinite(timeLimitSeconds), "the time limit {} s is not finite",
                timeLimitSeconds);
    if (timeLimitSeconds > 0.0)
        m_deadline = m_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(timeLimitSeconds));
}

std::uint64_t CpuWorkLimits::defaultMemoryBudgetBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long pageSize = ::sysconf(_SC_PAGESIZE);
    if (pages <= 0 || pageSize <= 0)
        return 4 * kGiB;
    const std::uint64_t physical =
        static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
    return std::clamp(physical / 4, 256 * kMiB, 4 * kGiB);
}

const CpuWorkLimits& CpuWorkLimits::defaults() {
    static const CpuWorkLimits limits;
    return limits;
}

void CpuWorkLimits::setNames(std::string memoryName, std::string timeName) {
    m_memoryName = std::move(memoryName);
    m_timeName = std::move(timeName);
}

double CpuWorkLimits::elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

void CpuWorkLimits::requireMemory(std::string_view structure, std::uint64_t bytes,
                                  std::string_view cause) const {
    if (bytes <= m_memoryBudgetBytes)
        return;
    throw CpuLimitError(fmt::format(
        "{} would need {:.0f} MiB ({}): over the CPU memory budget of {:.0f} "
        "MiB ({})",
        structure, std::ceil(mib(bytes)), cause, mib(m_memoryBudgetBytes), m_memoryName));
}

bool CpuWorkLimits::timeExceeded() const {
    return m_deadline && std::chrono::steady_clock::now() >= *m_deadline;
}

void CpuWorkLimits::checkTime(std::string_view stage) const {
    if (!timeExceeded())
        return;
    throw CpuLimitError(fmt::format("time limit of {:g} s ({}) reached in {} after {:.1f} s",
                                    m_timeLimitSeconds, m_timeName, stage, elapsedSeconds()));
}

std::uint64_t denseGridBytes(int resolution, double bytesPerVoxel) {
    const double n = std::max(resolution, 0);
    const double bytes = std::ceil(n * n * n * bytesPerVoxel);
    return bytes >= 1.8e19 ? UINT64_MAX : static_cast<std::uint64_t>(bytes);
}

}  // namespace svogi
