// The table of the frame's settings (gpu/frame/render_settings.hpp), without GL: every value a
// setting writes reads back as the same options, a value that does not parse names the setting
// in the front end's words, and what a row says a change invalidates is what the change touches
// in RenderOptions (a trace setting changes only the cone options, the volume only the volume).

#include "gpu/frame/render_settings.hpp"

#include "core/error.hpp"
#include "core/setting_names.hpp"
#include "render_setting_values.hpp"

#include <gtest/gtest.h>

#include <set>

namespace svogi {
namespace {

// The options as JSON, with the cone trace's and the volume's parts taken out.
nlohmann::json withoutTrace(const RenderOptions& o) {
    nlohmann::json j = o.toJson();
    j.erase("cone_trace");
    j.erase("volume");
    return j;
}

std::string messageOf(const RenderSetting& s, const std::string& value) {
    RenderOptions o;
    try {
        applyRenderSetting(o, s, value);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(RenderSettings, EveryValueReadsBackAsWrittenAndKeysAreUnique) {
    std::set<std::string_view> keys;
    for (const RenderSetting& s : renderSettings()) {
        SCOPED_TRACE(std::string(s.key));
        EXPECT_TRUE(keys.insert(s.key).second);
        EXPECT_EQ(findRenderSetting(s.key), &s);
        ASSERT_TRUE(s.get != nullptr && s.set != nullptr);
        EXPECT_FALSE(s.label.empty() || s.help.empty());
        const RenderOptions defaults;
        // The default written and read again leaves the options as they were.
        RenderOptions o;
        applyRenderSetting(o, s, s.get(defaults));
        EXPECT_EQ(o.toJson(), defaults.toJson());
        // Every word, each end of the range and both states of a switch read back.
        std::vector<std::string> values(s.words.begin(), s.words.end());
        if (s.words.empty() && s.type == SettingType::Integer)
            values = {std::to_string(static_cast<int>(s.low)),
                      std::to_string(static_cast<int>(s.high))};
        if (s.words.empty() && s.type == SettingType::Number)
            values = {fmt::format("{}", static_cast<float>(s.low)),
                      fmt::format("{}", static_cast<float>(s.high))};
        if (s.type == SettingType::Switch)
            values = {"on", "off"};
        ASSERT_FALSE(values.empty());
        for (const std::string& v : values) {
            applyRenderSetting(o, s, v);
            EXPECT_EQ(s.get(o), v);
        }
        if (s.type == SettingType::Word || !s.words.empty()) {
            bool listed = false;
            for (const std::string_view w : s.words)
                listed = listed || w == s.get(defaults);
            EXPECT_TRUE(listed) << "the default " << s.get(defaults) << " is not a word";
        }
        if (s.words.empty() && s.type != SettingType::Switch && s.type != SettingType::Word) {
            const double v = std::stod(s.get(defaults));
            EXPECT_LE(s.low, v);
            EXPECT_GE(s.high, v);
        }
    }
    EXPECT_EQ(findRenderSetting("no-such-setting"), nullptr);
}

TEST(RenderSettings, ATraceSettingChangesOnlyTheConeOptionsAndTheVolumeOnlyTheVolume) {
    for (const RenderSetting& s : renderSettings()) {
        SCOPED_TRACE(std::string(s.key));
        const RenderOptions before;
        RenderOptions after;
        const std::string value = otherValue(s, before);
        const SettingEffect effect = applyRenderSetting(after, s, value);
        EXPECT_EQ(s.get(after), value);
        EXPECT_NE(after.toJson(), before.toJson()) << "the change changed nothing";
        switch (effect) {
            case SettingEffect::Shown:
                EXPECT_EQ(after.volume == before.volume, false);
                EXPECT_EQ(withoutTrace(after), withoutTrace(before));
                EXPECT_EQ(after.cone.toJson(), before.cone.toJson());
                break;
            case SettingEffect::Trace:
                EXPECT_EQ(withoutTrace(after), withoutTrace(before));
                EXPECT_EQ(after.volume, before.volume);
                break;
            case SettingEffect::Rebuild:
                break;  // anything may change
        }
    }
}

TEST(RenderSettings, AValueThatDoesNotParseNamesTheSettingInTheFrontEndsWords) {
    const RenderSetting& cones = *findRenderSetting("cones");
    const RenderSetting& aperture = *findRenderSetting("aperture");
    const RenderSetting& mode = *findRenderSetting("mode");
    const RenderSetting& interleaved = *findRenderSetting("interleaved-cones");
    {
        const SettingNamerScope flags(flagName);
        EXPECT_EQ(messageOf(cones, "2x"), "--cones 2x: expected an integer");
        EXPECT_EQ(messageOf(cones, ""), "--cones: expected an integer");
        EXPECT_EQ(messageOf(aperture, "inf"), "--aperture inf: expected a finite number");
        EXPECT_EQ(messageOf(aperture, "1e39"), "--aperture 1e39: expected a finite number");
        EXPECT_EQ(messageOf(mode, "shiny"),
                  "--mode shiny: unknown mode (expected gi, direct, indirect, specular, ao, "
                  "phong or voxels)");
        EXPECT_EQ(messageOf(interleaved, "maybe"), "--interleaved-cones maybe: expected on or off");
    }
    const SettingNamerScope viewer([](std::string_view key, std::string_view value) {
        return fmt::format("set {} {}", key, value);
    });
    EXPECT_EQ(messageOf(cones, "many"), "set cones many: expected an integer");
}

}  // namespace svogi
