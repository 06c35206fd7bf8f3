#pragma once
// The frame's settings that a front end changes by name, in one table: each with its key, how
// its value is written and read, the range its controls offer and what a change of it
// invalidates. The command line (tools/render_arguments), the viewer's `set` command
// (tools/viewer/view_session) and the viewer's panel (tools/viewer/viewer_panel) are made from
// it, so that a new setting is one row of render_settings.cpp. No GL.
//
// Values are words as a user types them ("octree", "64", "0.5", "on"). A value that does not
// parse is an svogi::Error naming the setting in the front end's words (core/setting_names.hpp);
// whether the options work together is RenderOptions::validate's to say, after the change.

#include "gpu/frame/render_options.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace svogi {

/// How a setting's value is written: one of its words, an integer, a finite number, or on/off.
enum class SettingType { Word, Integer, Number, Switch };

/// What a change of the setting invalidates, from the least to the most.
enum class SettingEffect {
    Shown,    ///< only which volume is shown (RenderOptions::volume)
    Trace,    ///< the cone trace's options (RenderOptions::cone): the voxels and their light stay
    Rebuild,  ///< the voxels, their light or the structures that hold them: built again
};

/// The section of the viewer's panel that shows it.
enum class SettingGroup { View, Cones, Voxels, Lights, Dynamic };

struct RenderSetting {
    std::string_view key;    ///< "res": the flag --res, the viewer's `set res 64`
    std::string_view label;  ///< the panel's words for it
    /// The command line's; a switch's says what is on ("interleaved diffuse cones (...)").
    std::string_view help;
    SettingType type = SettingType::Word;
    SettingGroup group = SettingGroup::View;
    SettingEffect effect = SettingEffect::Trace;
    /// Word: its values. Integer: the values a panel offers (empty: a slider over low..high).
    std::vector<std::string_view> words;
    double low = 0.0, high = 0.0;  ///< Integer, Number: the range of a panel's slider
    /// The value in `options`, as it is written.
    std::string (*get)(const RenderOptions& options) = nullptr;
    /// Sets the already parsed value (a word of `words`, an integer, a number, or on/off as
    /// "on"/"off"); applyRenderSetting parses.
    void (*set)(RenderOptions& options, const std::string& value) = nullptr;
    /// Whether a panel shows it for these options (null: always), e.g. the voxel level only in
    /// mode voxels.
    bool (*shown)(const RenderOptions& options) = nullptr;
};

/// Every setting, in the order a front end lists them.
const std::vector<RenderSetting>& renderSettings();

/// The setting of `key`, or null.
const RenderSetting* findRenderSetting(std::string_view key);

/// `value` of setting `key` as an integer, a finite float or a switch (on/off); svogi::Error
/// naming settingName(key, value) otherwise. applyRenderSetting parses with them, and so do the
/// viewer's own settings (its lights' and materials' fields).
int parseSettingInteger(std::string_view key, const std::string& value);
float parseSettingNumber(std::string_view key, const std::string& value);
bool parseSettingSwitch(std::string_view key, const std::string& value);

/// Sets `setting` to `value` in `options`; svogi::Error naming the setting and its value for a
/// value that does not parse as its type (or is not one of its words). Returns what the change
/// invalidates; the options are not validated here.
SettingEffect applyRenderSetting(RenderOptions& options, const RenderSetting& setting,
                                 const std::string& value);

}  // namespace svogi
