#pragma once
// For the tests of the settings table (gpu/frame/render_settings.hpp): a value of a setting
// other than the one it has.

#include "gpu/frame/render_settings.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

namespace svogi {

// A value of `s` other than its value in `o`, inside the range its controls offer.
inline std::string otherValue(const RenderSetting& s, const RenderOptions& o) {
    const std::string current = s.get(o);
    for (const std::string_view w : s.words)
        if (w != current)
            return std::string(w);
    switch (s.type) {
        case SettingType::Integer:
            return std::to_string(std::stoi(current) == static_cast<int>(s.low)
                                      ? static_cast<int>(s.low) + 1
                                      : static_cast<int>(s.low));
        case SettingType::Number:
            // As a float writes itself, so that it reads back as written.
            return fmt::format("{}", static_cast<float>(0.5 * (s.low + s.high) == std::stod(current)
                                                            ? s.low
                                                            : 0.5 * (s.low + s.high)));
        case SettingType::Switch:
            return current == "on" ? "off" : "on";
        case SettingType::Word:
            break;
    }
    ADD_FAILURE() << s.key << " has no other value";
    return current;
}

}  // namespace svogi
