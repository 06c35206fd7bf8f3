// How messages name a setting (core/setting_names.hpp): by its key without a front end, as the
// flag that carried it on the command line, and in a front end's own words inside its scope.
#include "core/setting_names.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace svogi;

TEST(SettingNames, ASettingIsItsKeyWithoutAFrontEnd) {
    EXPECT_EQ(settingName("res"), "res");
    EXPECT_EQ(settingName("res", "3"), "res 3");
}

TEST(SettingNames, TheCommandLineNamesTheFlagAndItsSwitches) {
    EXPECT_EQ(flagName("shadow-res", "0"), "--shadow-res 0");
    EXPECT_EQ(flagName("memory-budget", ""), "--memory-budget");
    EXPECT_EQ(flagName("interleaved-cones", "off"), "--no-interleaved-cones");
    EXPECT_EQ(flagName("split", "on"), "--split");
}

TEST(SettingNames, AScopeNamesSettingsWhileItLivesAndRestoresTheNamesBefore) {
    {
        const SettingNamerScope flags(flagName);
        EXPECT_EQ(settingName("res", "3"), "--res 3");
        {
            const SettingNamerScope viewer([](std::string_view key, std::string_view value) {
                return "set " + std::string(key) + " " + std::string(value);
            });
            EXPECT_EQ(settingName("res", "3"), "set res 3");
        }
        EXPECT_EQ(settingName("bounces", "9"), "--bounces 9");
    }
    EXPECT_EQ(settingName("res", "3"), "res 3");
}
