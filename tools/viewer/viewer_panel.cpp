#include "tools/viewer/viewer_panel.hpp"

#include "gpu/frame/render_settings.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

namespace svogi::viewer {

namespace {

std::string num(float v) {
    return fmt::format("{:.9g}", v);
}
std::string vec3(const glm::vec3& v) {
    return fmt::format("{:.9g},{:.9g},{:.9g}", v.x, v.y, v.z);
}

ViewCommand setCommand(std::string key, std::string value) {
    ViewCommand c;
    c.kind = ViewCommandKind::Set;
    c.key = std::move(key);
    c.value = std::move(value);
    return c;
}

// A combo over fixed words; true (and `current` changed) when one was picked.
bool wordCombo(const char* label, std::string& current,
               const std::vector<std::string_view>& words) {
    bool changed = false;
    if (ImGui::BeginCombo(label, current.c_str())) {
        for (const std::string_view w : words) {
            const bool selected = current == w;
            if (ImGui::Selectable(std::string(w).c_str(), selected) && !selected) {
                current = w;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

// The control of one setting of the table (gpu/frame/render_settings.hpp): a combo over its
// words, a slider over its range or a checkbox; the new value when it was changed.
std::optional<std::string> settingControl(const RenderSetting& s, const RenderOptions& o) {
    const std::string label(s.label);
    std::string current = s.get(o);
    if (!s.words.empty()) {
        if (wordCombo(label.c_str(), current, s.words))
            return current;
        return std::nullopt;
    }
    switch (s.type) {
        case SettingType::Word:
            break;
        case SettingType::Integer: {
            int v = 0;
            std::from_chars(current.data(), current.data() + current.size(), v);
            if (ImGui::SliderInt(label.c_str(), &v, static_cast<int>(s.low),
                                 static_cast<int>(s.high)))
                return std::to_string(v);
            break;
        }
        case SettingType::Number: {
            float v = 0.0f;
            std::from_chars(current.data(), current.data() + current.size(), v);
            if (ImGui::SliderFloat(label.c_str(), &v, static_cast<float>(s.low),
                                   static_cast<float>(s.high), "%.3g"))
                return num(v);
            break;
        }
        case SettingType::Switch: {
            bool on = current == "on";
            if (ImGui::Checkbox(label.c_str(), &on))
                return std::string(on ? "on" : "off");
            break;
        }
    }
    return std::nullopt;
}

std::string mib(std::size_t bytes) {
    return fmt::format("{:.2f} MiB", static_cast<double>(bytes) / 1048576.0);
}

}  // namespace

glm::vec2 panelFirstSize(const glm::vec2& window) {
    return {std::clamp(window.x / 3.0f, 200.0f, 520.0f),
            std::max(window.y - 2.0f * kPanelMargin, 100.0f)};
}

PanelFrameStats panelFrameStats(const std::deque<float>& frameMs, std::size_t window) {
    PanelFrameStats stats;
    stats.frameMs = frameMs;
    const std::size_t n = std::min(window, frameMs.size());
    if (n == 0)
        return stats;
    double sum = 0.0;
    for (std::size_t i = frameMs.size() - n; i < frameMs.size(); ++i)
        sum += static_cast<double>(frameMs[i]);
    stats.frames = static_cast<int>(n);
    stats.meanMs = static_cast<float>(sum / static_cast<double>(n));
    stats.fps = sum > 0.0 ? static_cast<float>(1000.0 * static_cast<double>(n) / sum) : 0.0f;
    return stats;
}

std::vector<ViewCommand> ViewerPanel::draw(ViewSession& session, const PanelFrameStats& stats,
                                           bool& screenshot) {
    std::vector<ViewCommand> out;
    auto set = [&](std::string key, std::string value) {
        out.push_back(setCommand(std::move(key), std::move(value)));
    };
    const ViewSessionOptions& o = session.options();
    const ViewFrame& frame = session.lastFrame();

    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const glm::vec2 size = panelFirstSize({display.x, display.y});
    ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(size.x, size.y), ImGuiCond_FirstUseEver);
    ImGui::Begin("svogi");
    // Both over the same frames: the rate is 1000 / the mean time.
    ImGui::Text("%.1f fps, %.1f ms (last %d frames)", static_cast<double>(stats.fps),
                static_cast<double>(stats.meanMs), stats.frames);
    ImGui::Text("trace %dx%d%s", frame.width, frame.height,
                frame.reduced ? " (moving: reduced)" : "");
    ImGui::TextWrapped("last frame: %s", frame.why.c_str());
    if (!stats.frameMs.empty()) {
        const std::vector<float> ms(stats.frameMs.begin(), stats.frameMs.end());
        const float top = *std::max_element(ms.begin(), ms.end());
        ImGui::PlotLines("frame ms", ms.data(), static_cast<int>(ms.size()), 0, nullptr, 0.0f,
                         std::max(top, 16.0f), ImVec2(0, 50));
    }
    screenshot = ImGui::Button("Screenshot (F2)");

    // The table's settings of one section, those that apply to the options shown.
    auto drawSettings = [&](SettingGroup group) {
        for (const RenderSetting& setting : renderSettings())
            if (setting.group == group && (setting.shown == nullptr || setting.shown(o.render)))
                if (std::optional<std::string> value = settingControl(setting, o.render))
                    set(std::string(setting.key), std::move(*value));
    };
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
        drawSettings(SettingGroup::View);
        bool split = o.split;
        if (ImGui::Checkbox("split: dense | octree", &split))
            set("split", split ? "on" : "off");
        float scale = o.movingScale;
        if (ImGui::SliderFloat("moving scale", &scale, 0.1f, 1.0f, "%.2f"))
            set("moving-scale", num(scale));
    }
    if (ImGui::CollapsingHeader("Cones"))
        drawSettings(SettingGroup::Cones);
    if (ImGui::CollapsingHeader("Voxels"))
        drawSettings(SettingGroup::Voxels);
    const std::vector<std::string> dynamicNames = session.dynamicMeshNames();
    if (!dynamicNames.empty() && ImGui::CollapsingHeader("Dynamic objects")) {
        std::string current = dragMesh(session);
        if (ImGui::BeginCombo("drag", current.c_str())) {
            for (const std::string& name : dynamicNames)
                if (ImGui::Selectable(name.c_str(), name == current))
                    m_dragMesh = name;
            ImGui::EndCombo();
        }
        ImGui::TextWrapped("Ctrl + left drag moves it in the view plane; the buttons by 5 cm.");
        const char* labels[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};
        for (int b = 0; b < 6; ++b) {
            if (b > 0)
                ImGui::SameLine();
            if (ImGui::Button(labels[b])) {
                ViewCommand c;
                c.kind = ViewCommandKind::Drag;
                c.key = dragMesh(session);
                c.values[static_cast<std::size_t>(b / 2)] = b % 2 == 0 ? -0.05f : 0.05f;
                out.push_back(c);
            }
        }
        drawSettings(SettingGroup::Dynamic);
    }
    if (ImGui::CollapsingHeader("Lights")) {
        drawSettings(SettingGroup::Lights);
        for (std::size_t i = 0; i < session.scene().lights.size(); ++i) {
            const Light& l = session.scene().lights[i];
            const std::string prefix = fmt::format("light.{}.", i);
            ImGui::PushID(static_cast<int>(i));
            ImGui::Text("%zu: %s (%s)", i, l.name.c_str(), toString(l.type));
            float intensity = l.intensity;
            if (ImGui::DragFloat("intensity", &intensity, std::max(0.01f, intensity * 0.01f), 0.0f,
                                 1e6f))
                set(prefix + "intensity", num(intensity));
            glm::vec3 color = l.color;
            if (ImGui::ColorEdit3("colour", &color.x))
                set(prefix + "color", vec3(color));
            if (l.type == LightType::Directional) {
                // The sun's angles, kept here (a direction straight down has no azimuth).
                auto [it, fresh] = m_sunAngles.try_emplace(i);
                if (fresh) {
                    const glm::vec3 from = -l.direction;
                    it->second = {glm::degrees(std::atan2(from.x, from.z)),
                                  glm::degrees(std::asin(std::clamp(from.y, -1.0f, 1.0f)))};
                }
                if (ImGui::SliderFloat2("azimuth, elevation", &it->second.x, -180.0f, 180.0f,
                                        "%.1f")) {
                    it->second.y = std::clamp(it->second.y, -90.0f, 90.0f);
                    set(prefix + "sun", fmt::format("{:.9g},{:.9g}", it->second.x, it->second.y));
                }
            } else {
                float radius = l.radius;
                if (ImGui::SliderFloat("radius (m)", &radius, 0.0f, 1.0f, "%.3f"))
                    set(prefix + "radius", num(radius));
                glm::vec3 p = l.position;
                if (ImGui::DragFloat3("position", &p.x, 0.01f))
                    set(prefix + "position", vec3(p));
            }
            ImGui::PopID();
        }
    }
    if (ImGui::CollapsingHeader("Materials")) {
        for (std::size_t i = 0; i < session.scene().materials.size(); ++i) {
            const Material& m = session.scene().materials[i];
            const std::string prefix = fmt::format("material.{}.", i);
            ImGui::PushID(1000 + static_cast<int>(i));
            if (ImGui::TreeNode(fmt::format("{}: {}", i, m.name).c_str())) {
                glm::vec3 base = glm::vec3(m.baseColorFactor);
                if (ImGui::ColorEdit3("base colour", &base.x))
                    set(prefix + "base", vec3(base));
                glm::vec3 emission = m.emission();
                if (ImGui::ColorEdit3("emission", &emission.x,
                                      ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float))
                    set(prefix + "emission", vec3(emission));
                float roughness = m.roughness;
                if (ImGui::SliderFloat("roughness", &roughness, 0.0f, 1.0f, "%.2f"))
                    set(prefix + "roughness", num(roughness));
                float metallic = m.metallic;
                if (ImGui::SliderFloat("metallic", &metallic, 0.0f, 1.0f, "%.2f"))
                    set(prefix + "metallic", num(metallic));
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
    }
    if (ImGui::CollapsingHeader("Stages and memory", ImGuiTreeNodeFlags_DefaultOpen))
        drawStages(session);
    ImGui::End();
    return out;
}

void ViewerPanel::drawStages(ViewSession& session) {
    for (const VolumeKind kind : {VolumeKind::Dense, VolumeKind::Octree}) {
        if (!session.hasPipeline(kind) || !(session.split() || session.volume() == kind))
            continue;
        RenderPipeline& p = session.pipeline(kind);
        ImGui::Text("%s", toString(kind));
        // The latest sample of each stage, from the change of the timer's running totals.
        std::map<std::string, const StageTiming*> byStage;
        const std::vector<StageTiming> timings = p.timer().results();
        for (const StageTiming& t : timings) {
            LastTiming& last = m_last[fmt::format("{}/{}", toString(kind), t.stage)];
            if (t.samples > last.gpuSamples)
                last.gpuMs = (t.gpuMsTotal - last.gpuTotal) /
                             static_cast<double>(t.samples - last.gpuSamples);
            if (t.cpuSamples > last.cpuSamples)
                last.cpuMs = (t.cpuMsTotal - last.cpuTotal) /
                             static_cast<double>(t.cpuSamples - last.cpuSamples);
            last.gpuTotal = t.gpuMsTotal;
            last.cpuTotal = t.cpuMsTotal;
            last.gpuSamples = t.samples;
            last.cpuSamples = t.cpuSamples;
        }
        if (ImGui::BeginTable(toString(kind), 4,
                              ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
            ImGui::TableSetupColumn("stage");
            ImGui::TableSetupColumn("last frame", ImGuiTableColumnFlags_WidthStretch);
            ImGui::TableSetupColumn("GPU ms");
            ImGui::TableSetupColumn("CPU ms");
            ImGui::TableHeadersRow();
            for (const StageDecision& d : p.stagePlan()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(d.stage.c_str());
                ImGui::TableNextColumn();
                if (d.ran && !d.detail.empty())
                    ImGui::Text("ran: %s", d.detail.c_str());
                else if (d.ran)
                    ImGui::TextUnformatted("ran");
                else
                    ImGui::TextDisabled("skipped: %s", session.reasonWords(d.reason).c_str());
                const auto it = m_last.find(fmt::format("{}/{}", toString(kind), d.stage));
                ImGui::TableNextColumn();
                if (it != m_last.end())
                    ImGui::Text("%.2f", it->second.gpuMs);
                ImGui::TableNextColumn();
                if (it != m_last.end())
                    ImGui::Text("%.2f", it->second.cpuMs);
            }
            ImGui::EndTable();
        }
        std::size_t total = 0;
        const nlohmann::json memory = p.memoryBytes();
        for (const auto& [name, bytes] : memory.items()) {
            ImGui::BulletText("%s: %s", name.c_str(), mib(bytes.get<std::size_t>()).c_str());
            total += bytes.get<std::size_t>();
        }
        ImGui::Text("GPU memory: %s", mib(total).c_str());
    }
}

std::string ViewerPanel::dragMesh(const ViewSession& session) const {
    const std::vector<std::string> names = session.dynamicMeshNames();
    if (std::find(names.begin(), names.end(), m_dragMesh) != names.end())
        return m_dragMesh;
    return names.empty() ? std::string() : names.front();
}

}  // namespace svogi::viewer
