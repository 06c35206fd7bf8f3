#include "gpu/frame/render_settings.hpp"

#include "core/error.hpp"
#include "core/setting_names.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace svogi {

namespace {

std::string number(float value) {
    return fmt::format("{}", value);
}

const char* onOff(bool on) {
    return on ? "on" : "off";
}

// Values applyRenderSetting has checked.
float toNumber(const std::string& value) {
    float v = 0.0f;
    std::from_chars(value.data(), value.data() + value.size(), v);
    return v;
}

int toInteger(const std::string& value) {
    int v = 0;
    std::from_chars(value.data(), value.data() + value.size(), v);
    return v;
}

std::string wordList(const std::vector<std::string_view>& words) {
    std::string list;
    for (std::size_t i = 0; i < words.size(); ++i)
        list += fmt::format("{}{}", i == 0 ? "" : i + 1 == words.size() ? " or " : ", ", words[i]);
    return list;
}

std::vector<RenderSetting> makeSettings() {
    using T = SettingType;
    using G = SettingGroup;
    using E = SettingEffect;
    std::vector<RenderSetting> s;
    // View.
    {
        RenderSetting r;
        r.key = "volume";
        r.label = "volume";
        r.help = "Voxel structure";
        r.type = T::Word;
        r.group = G::View;
        r.effect = E::Shown;
        r.words = {"octree", "dense"};
        r.get = [](const RenderOptions& o) -> std::string { return toString(o.volume); };
        r.set = [](RenderOptions& o, const std::string& v) { o.volume = parseVolumeKind(v); };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "mode";
        r.label = "mode";
        r.help = "What the image shows";
        r.type = T::Word;
        r.group = G::View;
        r.words = {"gi", "direct", "indirect", "specular", "ao", "phong", "voxels"};
        r.get = [](const RenderOptions& o) -> std::string { return toString(o.cone.mode); };
        r.set = [](RenderOptions& o, const std::string& v) { o.cone.mode = parseConeTraceMode(v); };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "voxel-level";
        r.label = "voxel level";
        r.help = "Mip level for --mode voxels";
        r.type = T::Integer;
        r.group = G::View;
        r.low = 0;
        r.high = 8;
        r.get = [](const RenderOptions& o) { return std::to_string(o.cone.voxelLevel); };
        r.set = [](RenderOptions& o, const std::string& v) { o.cone.voxelLevel = toInteger(v); };
        r.shown = [](const RenderOptions& o) { return o.cone.mode == ConeTraceMode::Voxels; };
        s.push_back(std::move(r));
    }
    // Cones.
    {
        RenderSetting r;
        r.key = "cones";
        r.label = "diffuse cones";
        r.help = "Diffuse cones";
        r.type = T::Integer;
        r.group = G::Cones;
        r.low = 1;
        r.high = 16;
        r.get = [](const RenderOptions& o) { return std::to_string(o.cone.diffuseCones); };
        r.set = [](RenderOptions& o, const std::string& v) { o.cone.diffuseCones = toInteger(v); };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "interleaved-cones";
        r.label = "interleaved cones (4x4, filtered)";
        r.help =
            "interleaved diffuse cones (each pixel of a 4x4 tile turns its cone set about the "
            "normal and a filter averages the gather on each surface; off: one set at every pixel, "
            "unfiltered; docs/cone_model.md)";
        r.type = T::Switch;
        r.group = G::Cones;
        r.get = [](const RenderOptions& o) -> std::string {
            return onOff(o.cone.interleavedCones);
        };
        r.set = [](RenderOptions& o, const std::string& v) { o.cone.interleavedCones = v == "on"; };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "temporal-history";
        r.label = "temporal history";
        r.help =
            "Temporal accumulation of the diffuse gather over frames: the share of "
            "the last frame's light kept at each surface point, in [0, 1), from the "
            "second frame of a sequence on (0: off; 0.92, svogi render's default, "
            "meets the motion targets with a lag of 12.5 frames; docs/cone_model.md "
            "section 7)";
        r.type = T::Number;
        r.group = G::Cones;
        r.low = 0.0;
        r.high = 0.95;
        r.get = [](const RenderOptions& o) { return number(o.cone.temporalHistory); };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.cone.temporalHistory = toNumber(v);
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "aperture";
        r.label = "aperture (deg)";
        r.help = "Diffuse cone aperture, degrees";
        r.type = T::Number;
        r.group = G::Cones;
        r.low = 10.0;
        r.high = 90.0;
        r.get = [](const RenderOptions& o) { return number(o.cone.diffuseApertureDeg); };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.cone.diffuseApertureDeg = toNumber(v);
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "step-factor";
        r.label = "step factor";
        r.help =
            "Cone sample spacing, in texel layers of the sampled level "
            "(cone_tracing.glsl)";
        r.type = T::Number;
        r.group = G::Cones;
        r.low = ConeTraceOptions::kMinStepFactor;
        r.high = ConeTraceOptions::kMaxStepFactor;
        r.get = [](const RenderOptions& o) { return number(o.cone.stepFactor); };
        r.set = [](RenderOptions& o, const std::string& v) { o.cone.stepFactor = toNumber(v); };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "cone-offset";
        r.label = "cone offset (voxels)";
        r.help =
            "Diffuse, specular and AO cone start offset along the normal, voxels of "
            "the surface's layer";
        r.type = T::Number;
        r.group = G::Cones;
        r.low = 0.0;
        r.high = 4.0;
        r.get = [](const RenderOptions& o) { return number(o.cone.coneOffsetVoxels); };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.cone.coneOffsetVoxels = toNumber(v);
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "shadow-cone-offset";
        r.label = "shadow cone offset";
        r.help =
            "Shadow cone start offset along the normal, voxels of the surface's "
            "layer";
        r.type = T::Number;
        r.group = G::Cones;
        r.low = 0.0;
        r.high = 4.0;
        r.get = [](const RenderOptions& o) { return number(o.cone.shadowConeOffsetVoxels); };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.cone.shadowConeOffsetVoxels = toNumber(v);
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "shadows";
        r.label = "shadows";
        r.help =
            "Direct light's shadows: maps (the lights' shadow maps, soft for sphere "
            "lights), cones (cone-traced through the voxels) or none (unshadowed)";
        r.type = T::Word;
        r.group = G::Cones;
        r.words = {"maps", "cones", "none"};
        r.get = [](const RenderOptions& o) -> std::string {
            return toString(o.cone.directShadows);
        };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.cone.directShadows = parseDirectShadows(v);
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "cone-max-distance";
        r.label = "cone max distance";
        r.help = "How far cones go, as a fraction of the volume's side";
        r.type = T::Number;
        r.group = G::Cones;
        r.low = 0.05;
        r.high = 1.0;
        r.get = [](const RenderOptions& o) { return number(o.cone.maxDistance); };
        r.set = [](RenderOptions& o, const std::string& v) { o.cone.maxDistance = toNumber(v); };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "empty-space-skipping";
        r.label = "empty-space skipping";
        r.help =
            "empty-space skipping (cones step over empty octree regions; off: every step is "
            "sampled, the same image, slower)";
        r.type = T::Switch;
        r.group = G::Cones;
        r.get = [](const RenderOptions& o) -> std::string {
            return onOff(o.cone.emptySpaceSkipping);
        };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.cone.emptySpaceSkipping = v == "on";
        };
        s.push_back(std::move(r));
    }
    // Voxels.
    {
        RenderSetting r;
        r.key = "res";
        r.label = "resolution";
        r.help = "Voxels per side (a power of two)";
        r.type = T::Integer;
        r.group = G::Voxels;
        r.effect = E::Rebuild;
        r.words = {"16", "32", "64", "128", "256", "512"};
        r.get = [](const RenderOptions& o) { return std::to_string(o.resolution); };
        r.set = [](RenderOptions& o, const std::string& v) { o.resolution = toInteger(v); };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "voxelize";
        r.label = "coverage";
        r.help = "Voxelizer coverage";
        r.type = T::Word;
        r.group = G::Voxels;
        r.effect = E::Rebuild;
        r.words = {"thin", "conservative"};
        r.get = [](const RenderOptions& o) -> std::string { return voxelizeModeName(o.voxelize); };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.voxelize = parseVoxelizeMode(v, settingName("voxelize", v));
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "voxelizer";
        r.label = "voxelizer";
        r.help =
            "How voxels are found: raster (the rasterizer on each triangle's dominant "
            "axis) or compute (triangle-parallel, Schwarz-Seidel tests)";
        r.type = T::Word;
        r.group = G::Voxels;
        r.effect = E::Rebuild;
        r.words = {"raster", "compute"};
        r.get = [](const RenderOptions& o) -> std::string {
            return voxelizeMethodName(o.voxelizer);
        };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.voxelizer = parseVoxelizeMethod(v, settingName("voxelizer", v));
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "filtering";
        r.label = "filtering";
        r.help =
            "Mip levels: anisotropic (6-direction voxels above the finest level) or "
            "isotropic";
        r.type = T::Word;
        r.group = G::Voxels;
        r.effect = E::Rebuild;
        r.words = {"anisotropic", "isotropic"};
        r.get = [](const RenderOptions& o) -> std::string {
            return o.mip.anisotropic ? "anisotropic" : "isotropic";
        };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.mip.anisotropic = v == "anisotropic";
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "brick-format";
        r.label = "brick format";
        r.help =
            "The octree's brick texels: rgba16f (8 bytes) or compact (RGB9_E5 radiance "
            "and a 16-bit opacity, 6 bytes; docs/octree.md, \"Brick formats\"); the dense volume "
            "stays RGBA16F";
        r.type = T::Word;
        r.group = G::Voxels;
        r.effect = E::Rebuild;
        r.words = {"rgba16f", "compact"};
        r.get = [](const RenderOptions& o) -> std::string {
            return brickFormatName(o.brickFormat);
        };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.brickFormat = parseBrickFormat(v, settingName("brick-format", v));
        };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "bounces";
        r.label = "bounces";
        r.help =
            "Bounces of light the voxels hold: 1 the direct light, each more one "
            "gather of the voxels' own light (1 to 8)";
        r.type = T::Integer;
        r.group = G::Voxels;
        r.effect = E::Rebuild;
        r.low = 1;
        r.high = 8;
        r.get = [](const RenderOptions& o) { return std::to_string(o.bounces); };
        r.set = [](RenderOptions& o, const std::string& v) { o.bounces = toInteger(v); };
        s.push_back(std::move(r));
    }
    {
        RenderSetting r;
        r.key = "full-plan";
        r.label = "full plan (every stage)";
        r.help =
            "the full plan (every stage, cone and mip level, also those the image does not read: "
            "the same image, slower, a check of the stage plan)";
        r.type = T::Switch;
        r.group = G::Voxels;
        r.effect = E::Rebuild;
        r.get = [](const RenderOptions& o) -> std::string { return onOff(!o.skipUnneeded); };
        r.set = [](RenderOptions& o, const std::string& v) { o.skipUnneeded = v != "on"; };
        s.push_back(std::move(r));
    }
    // Lights.
    {
        RenderSetting r;
        r.key = "shadow-res";
        r.label = "shadow map texels";
        r.help = "Shadow map texels per side";
        r.type = T::Integer;
        r.group = G::Lights;
        r.effect = E::Rebuild;
        r.words = {"256", "512", "1024", "2048", "4096"};
        r.get = [](const RenderOptions& o) { return std::to_string(o.shadow.resolution); };
        r.set = [](RenderOptions& o, const std::string& v) { o.shadow.resolution = toInteger(v); };
        s.push_back(std::move(r));
    }
    // Dynamic objects.
    {
        RenderSetting r;
        r.key = "dynamic-update";
        r.label = "update";
        r.help =
            "How a moved dynamic mesh is voxelized again: partial (only the dynamic "
            "meshes, into their own part) or full (everything, for comparison)";
        r.type = T::Word;
        r.group = G::Dynamic;
        r.effect = E::Rebuild;
        r.words = {"partial", "full"};
        r.get = [](const RenderOptions& o) -> std::string { return toString(o.dynamicUpdate); };
        r.set = [](RenderOptions& o, const std::string& v) {
            o.dynamicUpdate = parseDynamicUpdate(v);
        };
        s.push_back(std::move(r));
    }
    return s;
}

}  // namespace

const std::vector<RenderSetting>& renderSettings() {
    static const std::vector<RenderSetting> settings = makeSettings();
    return settings;
}

const RenderSetting* findRenderSetting(std::string_view key) {
    for (const RenderSetting& s : renderSettings())
        if (s.key == key)
            return &s;
    return nullptr;
}

int parseSettingInteger(std::string_view key, const std::string& value) {
    int v = 0;
    const char* end = value.data() + value.size();
    const auto [ptr, ec] = std::from_chars(value.data(), end, v);
    SVOGI_CHECK(!value.empty() && ec == std::errc() && ptr == end, "{}: expected an integer",
                settingName(key, value));
    return v;
}

float parseSettingNumber(std::string_view key, const std::string& value) {
    float v = 0.0f;
    const char* end = value.data() + value.size();
    const auto [ptr, ec] = std::from_chars(value.data(), end, v);
    SVOGI_CHECK(!value.empty() && ec == std::errc() && ptr == end && std::isfinite(v),
                "{}: expected a finite number", settingName(key, value));
    return v;
}

bool parseSettingSwitch(std::string_view key, const std::string& value) {
    SVOGI_CHECK(value == "on" || value == "off", "{}: expected on or off", settingName(key, value));
    return value == "on";
}

SettingEffect applyRenderSetting(RenderOptions& options, const RenderSetting& setting,
                                 const std::string& value) {
    switch (setting.type) {
        case SettingType::Word: {
            bool known = false;
            for (const std::string_view w : setting.words)
                known = known || w == value;
            SVOGI_CHECK(known, "{}: unknown {} (expected {})", settingName(setting.key, value),
                        setting.label, wordList(setting.words));
            break;
        }
        case SettingType::Integer:
            parseSettingInteger(setting.key, value);
            break;
        case SettingType::Number:
            parseSettingNumber(setting.key, value);
            break;
        case SettingType::Switch:
            parseSettingSwitch(setting.key, value);
            break;
    }
    setting.set(options, value);
    return setting.effect;
}

}  // namespace svogi
