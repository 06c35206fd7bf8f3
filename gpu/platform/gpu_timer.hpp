#pragma once
// Per-stage GPU and CPU times. Each stage is bracketed by a GL_TIME_ELAPSED query; queries come
// from a pool and are read only once GL_QUERY_RESULT_AVAILABLE says so (collect(false), once a
// frame), so timing never stalls the pipeline; collect(true) at the end of a run waits for the
// rest. CPU time is std::chrono around the same bracket: the time to issue the stage's
// commands (and, on llvmpipe, mostly to run them); with setFinishBrackets(true) (benchmarks)
// each bracket starts and ends with glFinish, so it is the stage's wall time on the device.
//
// GL_TIME_ELAPSED queries cannot nest, so neither can stages: beginStage while a stage is open
// throws.
//
// A GPU sample longer than the wall-clock time from its beginStage to its collection is
// impossible, so it is dropped (and counted): Mesa 22's llvmpipe reports its first
// TIME_ELAPSED query of a context as the system uptime. llvmpipe's queries also cover only
// rasterizer work: its compute dispatches run inside glDispatchCompute and time as ~0 on the
// GPU, so on llvmpipe the CPU column is the one that measures compute stages.

#include "gpu/platform/gl_objects.hpp"

#include <nlohmann/json_fwd.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace svogi {

/// Times of one stage over all its samples so far.
struct StageTiming {
    std::string stage;
    double gpuMs = 0.0;              ///< Mean GPU time per sample.
    double cpuMs = 0.0;              ///< Mean CPU time per sample.
    double gpuMsTotal = 0.0;         ///< Sum over GPU samples.
    double cpuMsTotal = 0.0;         ///< Sum over CPU samples.
    std::uint64_t samples = 0;       ///< GPU samples collected.
    std::uint64_t cpuSamples = 0;    ///< CPU samples (ahead of `samples` until collected).
    std::uint64_t gpuDiscarded = 0;  ///< Impossible GPU samples dropped (see above).
};

class GpuTimer {
  public:
    GpuTimer() = default;
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;
    GpuTimer(GpuTimer&&) = default;
    GpuTimer& operator=(GpuTimer&&) = default;

    /// Bench mode: glFinish before a stage's clock starts and before it stops, so that the CPU
    /// column is the wall time the device took for the stage (on llvmpipe, the only one that
    /// covers compute), not the time to issue its commands. It stalls the pipeline: for
    /// benchmarks (svogi bench), not for interactive frames.
    void setFinishBrackets(bool on) { m_finishBrackets = on; }
    bool finishBrackets() const { return m_finishBrackets; }

    /// Opens a stage (stage names are reported in the order first seen).
    void beginStage(const std::string& name);
    /// Closes the open stage.
    void endStage();

    /// Closes its stage when it goes out of scope.
    class Scope {
      public:
        Scope(GpuTimer& timer, const std::string& name) : m_timer(&timer) {
            timer.beginStage(name);
        }
        /// Times nothing when timer is null (stages take an optional timer).
        Scope(GpuTimer* timer, const std::string& name) : m_timer(timer) {
            if (timer != nullptr) {
                timer->beginStage(name);
            }
        }
        ~Scope() {
            if (m_timer != nullptr) {
                m_timer->endStage();
            }
        }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

      private:
        GpuTimer* m_timer;
    };
    /// A stage for the enclosing scope: `auto s = timer.scope("voxelize");`.
    [[nodiscard]] Scope scope(const std::string& name) { return Scope(*this, name); }

    /// Reads finished queries into the stage totals and returns them to the pool. wait=false
    /// reads only those already available; wait=true waits for all (end of run).
    void collect(bool wait);

    /// Queries issued and not yet collected.
    std::size_t pendingQueries() const { return m_pending.size(); }
    /// Query objects made so far (pooled ones are reused, so this stays small).
    std::size_t queriesCreated() const { return m_created; }

    /// Timings per stage, in the order stages were first begun.
    std::vector<StageTiming> results() const;
    /// A text table: stage, GPU ms, CPU ms, samples.
    std::string toTable() const;
    /// [{stage, gpu_ms, cpu_ms, samples, gpu_ms_total, cpu_ms_total, gpu_discarded}, ...]
    nlohmann::json toJson() const;
    /// Forgets all timings (pending queries are waited for and dropped).
    void reset();

  private:
    struct Pending {
        std::size_t stage;
        GlQuery query;
        std::chrono::steady_clock::time_point begun;
    };
    std::size_t stageIndex(const std::string& name);

    std::vector<StageTiming> m_stages;
    std::deque<Pending> m_pending;
    std::vector<GlQuery> m_pool;
    std::size_t m_created = 0;
    bool m_open = false;
    bool m_finishBrackets = false;
    std::size_t m_openStage = 0;
    GlQuery m_openQuery;
    std::chrono::steady_clock::time_point m_openStart;
};

}  // namespace svogi
