#include "core/setting_names.hpp"

#include <utility>

namespace svogi {

namespace {

std::string keyAndValue(std::string_view key, std::string_view value) {
    std::string name(key);
    if (!value.empty())
        name.append(" ").append(value);
    return name;
}

SettingNamer& currentNamer() {
    static SettingNamer namer = keyAndValue;
    return namer;
}

}  // namespace

std::string settingName(std::string_view key, std::string_view value) {
    return currentNamer()(key, value);
}

std::string flagName(std::string_view key, std::string_view value) {
    // The command line's switches are flags without a value: --split, --no-interleaved-cones.
    if (value == "on")
        return "--" + std::string(key);
    if (value == "off")
        return "--no-" + std::string(key);
    return "--" + keyAndValue(key, value);
}

SettingNamerScope::SettingNamerScope(SettingNamer namer)
    : m_previous(std::exchange(currentNamer(), std::move(namer))) {}

SettingNamerScope::~SettingNamerScope() {
    currentNamer() = std::move(m_previous);
}

}  // namespace svogi
