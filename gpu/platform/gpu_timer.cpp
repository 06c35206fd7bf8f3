#include "gpu/platform/gpu_timer.hpp"

#include "core/error.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace svogi {

namespace {

/// Past this many uncollected queries a frame loop has forgotten collect(false); reading the
/// available ones here keeps the pool bounded without ever waiting.
constexpr std::size_t kAutoCollectThreshold = 256;

}  // namespace

std::size_t GpuTimer::stageIndex(const std::string& name) {
    for (std::size_t i = 0; i < m_stages.size(); ++i) {
        if (m_stages[i].stage == name) {
            return i;
        }
    }
    m_stages.push_back(StageTiming{name});
    return m_stages.size() - 1;
}

void GpuTimer::beginStage(const std::string& name) {
    SVOGI_CHECK(!m_open,
                "GPU timer: stage '{}' begun inside stage '{}' (GL_TIME_ELAPSED "
                "queries cannot nest)",
                name, m_stages[m_openStage].stage);
    if (m_pending.size() >= kAutoCollectThreshold) {
        collect(false);
    }
    m_openStage = stageIndex(name);
    if (m_pool.empty()) {
        m_openQuery = GlQuery(GlQueryDesc{"svogi GpuTimer", GL_TIME_ELAPSED});
        ++m_created;
    } else {
        m_openQuery = std::move(m_pool.back());
        m_pool.pop_back();
    }
    m_open = true;
    // Bench mode: the previous stage's work (raster work can outlive its commands) is done
    // before this stage's clock starts.
    if (m_finishBrackets)
        glFinish();
    m_openStart = std::chrono::steady_clock::now();
    m_openQuery.begin();
}

void GpuTimer::endStage() {
    SVOGI_CHECK(m_open, "GPU timer: endStage without a stage");
    m_openQuery.end();
    if (m_finishBrackets)
        glFinish();
    const auto elapsed = std::chrono::steady_clock::now() - m_openStart;
    StageTiming& stage = m_stages[m_openStage];
    stage.cpuMsTotal += std::chrono::duration<double, std::milli>(elapsed).count();
    ++stage.cpuSamples;
    m_pending.push_back({m_openStage, std::move(m_openQuery), m_openStart});
    m_open = false;
}

void GpuTimer::collect(bool wait) {
    // Results usually arrive in issue order, but nothing requires it: check each.
    for (auto it = m_pending.begin(); it != m_pending.end();) {
        if (!wait && !it->query.resultAvailable()) {
            ++it;
            continue;
        }
        StageTiming& stage = m_stages[it->stage];
        const std::uint64_t gpuNs = it->query.result();
        const auto wallNs = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::steady_clock::now() - it->begun)
                                .count();
        if (gpuNs > static_cast<std::uint64_t>(wallNs)) {
            // Mesa llvmpipe answers a stage's first query with the system uptime on every run,
            // so this is not news worth a warning; the count is in the report (gpu_discarded).
            if (stage.gpuDiscarded++ == 0) {
                spdlog::debug(
                    "GPU timer: stage '{}' timed {:.3f} ms on the GPU within {:.3f} ms "
                    "of wall-clock time; the driver's sample is dropped",
                    stage.stage, static_cast<double>(gpuNs) * 1e-6,
                    static_cast<double>(wallNs) * 1e-6);
            }
        } else {
            stage.gpuMsTotal += static_cast<double>(gpuNs) * 1e-6;
            ++stage.samples;
        }
        m_pool.push_back(std::move(it->query));
        it = m_pending.erase(it);
    }
}

std::vector<StageTiming> GpuTimer::results() const {
    std::vector<StageTiming> out = m_stages;
    for (StageTiming& s : out) {
        s.gpuMs = s.samples > 0 ? s.gpuMsTotal / static_cast<double>(s.samples) : 0.0;
        s.cpuMs = s.cpuSamples > 0 ? s.cpuMsTotal / static_cast<double>(s.cpuSamples) : 0.0;
    }
    return out;
}

std::string GpuTimer::toTable() const {
    const std::vector<StageTiming> rows = results();
    std::size_t width = 5;  // "stage"
    for (const StageTiming& s : rows) {
        width = std::max(width, s.stage.size());
    }
    std::string out = fmt::format("{:<{}}  {:>10}  {:>10}  {:>8}\n", "stage", width, "GPU ms",
                                  "CPU ms", "samples");
    for (const StageTiming& s : rows) {
        out += fmt::format("{:<{}}  {:>10.3f}  {:>10.3f}  {:>8}\n", s.stage, width, s.gpuMs,
                           s.cpuMs, s.samples);
    }
    return out;
}

nlohmann::json GpuTimer::toJson() const {
    nlohmann::json out = nlohmann::json::array();
    for (const StageTiming& s : results()) {
        out.push_back({{"stage", s.stage},
                       {"gpu_ms", s.gpuMs},
                       {"cpu_ms", s.cpuMs},
                       {"samples", s.samples},
                       {"gpu_ms_total", s.gpuMsTotal},
                       {"cpu_ms_total", s.cpuMsTotal},
                       {"gpu_discarded", s.gpuDiscarded}});
    }
    return out;
}

void GpuTimer::reset() {
    if (m_open) {
        m_openQuery.end();
        m_pool.push_back(std::move(m_openQuery));
        m_open = false;
    }
    collect(true);
    m_stages.clear();
}

}  // namespace svogi
