#pragma once
// How a message names a setting (issue 27). The library says what is wrong with a value; the
// front end that carried the value says how it is written. core/ and gpu/ write each setting they
// mention as settingName("res") or settingName("res", "3"), and each front end names settings in
// its own words while it runs: the command line as flags ("--res 3", tools/main.cpp), the
// viewer's set command as "set res 3" (tools/viewer/view_session.cpp). Without a front end a
// setting is its key and value ("res 3").
//
// The namer is process-wide, set by the front end's scope on the thread that runs the frames:
// svogi's front ends drive the library from one thread.

#include <functional>
#include <string>
#include <string_view>

namespace svogi {

/// Names setting `key` ("res", "shadow-res", "memory-budget") given `value` ("3"; empty: the
/// setting alone).
using SettingNamer = std::function<std::string(std::string_view key, std::string_view value)>;

/// Setting `key`, with `value` when it is not empty, in the current front end's words.
std::string settingName(std::string_view key, std::string_view value = {});

/// The command line's words: "--KEY VALUE"; an "on"/"off" value of a switch is the switch
/// itself ("interleaved-cones", "off" -> "--no-interleaved-cones").
std::string flagName(std::string_view key, std::string_view value);

/// Names the settings with `namer` while it lives, and as before after.
class SettingNamerScope {
  public:
    explicit SettingNamerScope(SettingNamer namer);
    ~SettingNamerScope();
    SettingNamerScope(const SettingNamerScope&) = delete;
    SettingNamerScope& operator=(const SettingNamerScope&) = delete;

  private:
    SettingNamer m_previous;
};

}  // namespace svogi
