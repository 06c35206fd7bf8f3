#include "tools/render_arguments.hpp"

#include "core/error.hpp"
#include "tools/number_arguments.hpp"

#include <CLI/CLI.hpp>

#include <charconv>

namespace svogi::tools {

namespace {

// A CLI11 check that the text is an integer (a usage error otherwise, as for a typed option).
const CLI::Validator& integer() {
    static const CLI::Validator validator(
        [](std::string& text) -> std::string {
            int v = 0;
            const char* end = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), end, v);
            return !text.empty() && ec == std::errc() && ptr == end
                       ? std::string()
                       : fmt::format("'{}' is not an integer", text);
        },
        "", "INT");
    return validator;
}

}  // namespace

void RenderArguments::addTo(CLI::App& command, CLI::Option* eye) {
    for (const RenderSetting& s : renderSettings()) {
        Flag& flag = m_flags.emplace_back(Flag{.setting = &s, .option = nullptr, .value = {}});
        if (s.type == SettingType::Switch) {
            // The flag is the change: --full-plan turns an off switch on, --no-interleaved-cones
            // an on switch off.
            const bool on = s.get(options) == "on";
            flag.value = on ? "off" : "on";
            flag.option = command.add_flag(fmt::format("--{}{}", on ? "no-" : "", s.key))
                              ->description(fmt::format("Turn {} {}", on ? "off" : "on", s.help));
            continue;
        }
        flag.option =
            command.add_option(fmt::format("--{}", s.key), flag.value, std::string(s.help))
                ->default_str(s.get(options));
        if (s.type == SettingType::Integer) {
            flag.option->check(integer())->type_name("INT");
        } else if (s.type == SettingType::Number) {
            flag.option->check(finiteFloat())->type_name("FLOAT");
        } else {
            std::string words;
            for (const std::string_view w : s.words)
                words += fmt::format("{}{}", words.empty() ? "" : "|", w);
            flag.option->type_name(words);
        }
    }
    m_isotropic = command.add_flag("--isotropic")->description("The same as --filtering isotropic");
    CLI::Option* camera =
        command.add_option("--camera", options.camera, "Camera index")->capture_default_str();
    if (eye != nullptr)
        camera->excludes(eye);
    command
        .add_option("--memory-budget", memoryBudgetMiB,
                    "GPU memory for voxel structures, MiB (0: 4096); the shadow maps must fit "
                    "it too")
        ->check(finiteFloat());
}

RenderOptions RenderArguments::resolve() const {
    RenderOptions o = options;
    for (const Flag& flag : m_flags)
        if (flag.option->count() > 0)
            applyRenderSetting(o, *flag.setting, flag.value);
    if (m_isotropic->count() > 0)
        o.mip.anisotropic = false;
    SVOGI_CHECK(memoryBudgetMiB >= 0.0, "--memory-budget {} MiB is negative", memoryBudgetMiB);
    // A size_t of bytes holds 2^44 MiB; no device has a millionth of that.
    constexpr double kLargestBudgetMiB = 1ull << 40;
    SVOGI_CHECK(memoryBudgetMiB <= kLargestBudgetMiB,
                "--memory-budget {} MiB is over {:.0f} MiB, more than any device has",
                memoryBudgetMiB, kLargestBudgetMiB);
    o.memoryBudgetBytes = static_cast<std::size_t>(memoryBudgetMiB * 1048576.0);
    return o;
}

}  // namespace svogi::tools
