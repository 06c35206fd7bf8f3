#pragma once
// The memory and the time that long CPU work (the references of `svogi validate`) may take,
// the CPU side's counterpart of the GPU stages' memory budget. Every structure whose size comes
// from the input (a dense N^3 mask, a voxel list, a CGAL soup or tree, an OpenVDB band) is
// estimated and checked with requireMemory() BEFORE it is allocated, so a bad input ends with a
// one-line error naming the structure rather than with std::bad_alloc after the machine swapped;
// long loops call checkTime() (through a WorkTicker) so that the work stops at the deadline
// with a one-line error naming the stage.

#include "core/error.hpp"

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace svogi {

/// What requireMemory and checkTime throw: an svogi::Error that a caller which tolerates a
/// missing reference (an open mesh's solid set) must still let through.
class CpuLimitError : public Error {
  public:
    using Error::Error;
};

class CpuWorkLimits {
  public:
    /// The default budget and no time limit.
    CpuWorkLimits();
    /// `memoryBudgetBytes` > 0; `timeLimitSeconds` <= 0 means no time limit. The clock starts
    /// now.
    CpuWorkLimits(std::uint64_t memoryBudgetBytes, double timeLimitSeconds);

    /// Default budget: a quarter of the machine's physical memory, at most 4 GiB, at least
    /// 256 MiB (4 GiB where the memory cannot be queried).
    static std::uint64_t defaultMemoryBudgetBytes();
    /// A shared default-constructed instance, for callers that pass none.
    static const CpuWorkLimits& defaults();

    /// Names used in the messages for the two settings ("--cpu-memory-budget", "--time-limit"
    /// for the command line).
    void setNames(std::string memoryName, std::string timeName);

    std::uint64_t memoryBudgetBytes() const { return m_memoryBudgetBytes; }
    double timeLimitSeconds() const { return m_timeLimitSeconds; }
    double elapsedSeconds() const;

    /// Throws CpuLimitError "<structure> would need X MiB (<cause>): over the CPU memory budget
    /// of Y MiB (<name>)" when `bytes` exceeds the budget.
    void requireMemory(std::string_view structure, std::uint64_t bytes,
                       std::string_view cause) const;
    /// Whether the deadline has passed (thread-safe; for callbacks that must not throw).
    bool timeExceeded() const;
    /// Throws CpuLimitError "time limit of X s (<name>) reached in <stage> after Y s" when the
    /// deadline has passed.
    void checkTime(std::string_view stage) const;

  private:
    std::uint64_t m_memoryBudgetBytes;
    double m_timeLimitSeconds = 0.0;
    std::optional<std::chrono::steady_clock::time_point> m_deadline;
    std::chrono::steady_clock::time_point m_start;
    std::string m_memoryName = "CPU memory budget";
    std::string m_timeName = "time limit";
};

/// Calls CpuWorkLimits::checkTime every `interval` ticks: cheap enough for an inner loop.
class WorkTicker {
  public:
    WorkTicker(const CpuWorkLimits& limits, std::string stage, std::uint32_t interval = 1024)
        : m_limits(limits), m_stage(std::move(stage)), m_interval(interval) {}
    void tick() {
        if (++m_count >= m_interval) {
            m_count = 0;
            m_limits.checkTime(m_stage);
        }
    }
    void check() const { m_limits.checkTime(m_stage); }

  private:
    const CpuWorkLimits& m_limits;
    std::string m_stage;
    std::uint32_t m_interval;
    std::uint32_t m_count = 0;
};

/// Bytes of a dense per-voxel structure of `bytesPerVoxel` over an N^3 grid (fractions for bit
/// masks), saturating.
std::uint64_t denseGridBytes(int resolution, double bytesPerVoxel);

}  // namespace svogi
