#pragma once
// Writing small glTF files in tests: a document and its one binary buffer, saved as .gltf with
// a data: URI or an external .bin, or as .glb; and a 2x2 PNG to use as an image.

#include "loader_test_support.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace svogi::test {

namespace fs = std::filesystem;
using nlohmann::json;

// 2x2 RGBA PNG: red, green / blue, white with alpha 128.
inline const unsigned char kPng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d,
    0x24, 0x00, 0x00, 0x00, 0x13, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0xf8, 0xcf, 0xc0, 0xf0,
    0x1f, 0x0c, 0x81, 0x34, 0x08, 0x34, 0x00, 0x00, 0x49, 0x49, 0x09, 0x78, 0x9c, 0x51, 0x17, 0x92,
    0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
inline const std::string_view kPngBytes(reinterpret_cast<const char*>(kPng), sizeof(kPng));

inline std::string base64(std::string_view in) {
    static const char* kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < in.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16;
        if (i + 1 < in.size())
            v |= uint32_t(uint8_t(in[i + 1])) << 8;
        if (i + 2 < in.size())
            v |= uint32_t(uint8_t(in[i + 2]));
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += i + 1 < in.size() ? kAlphabet[(v >> 6) & 63] : '=';
        out += i + 2 < in.size() ? kAlphabet[v & 63] : '=';
    }
    return out;
}

inline constexpr int kFloat = 5126;
inline constexpr int kUShort = 5123;
inline constexpr int kUInt = 5125;
inline constexpr int kByte = 5120;
inline constexpr int kUByte = 5121;
inline constexpr int kShort = 5122;

// Builds a glTF document and its one binary buffer.
struct GltfBuilder {
    json doc = {{"asset", {{"version", "2.0"}}}};
    std::string bin;
    std::string rawExtras;

    int addView(std::string_view bytes, size_t stride = 0) {
        while (bin.size() % 4 != 0)
            bin.push_back('\0');
        json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
        if (stride != 0)
            view["byteStride"] = stride;
        bin.append(bytes);
        doc["bufferViews"].push_back(view);
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }
    int addAccessor(int view, int componentType, size_t count, const char* type) {
        doc["accessors"].push_back({{"bufferView", view},
                                    {"componentType", componentType},
                                    {"count", count},
                                    {"type", type}});
        return static_cast<int>(doc["accessors"].size()) - 1;
    }
    template <typename T>
    int add(const std::vector<T>& values, int componentType, size_t components, const char* type) {
        const std::string_view bytes(reinterpret_cast<const char*>(values.data()),
                                     values.size() * sizeof(T));
        return addAccessor(addView(bytes), componentType, values.size() / components, type);
    }
    int addVec3(const std::vector<float>& v) { return add(v, kFloat, 3, "VEC3"); }

    void finishBuffer(const std::string& uri) {
        doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
        if (!uri.empty())
            doc["buffers"][0]["uri"] = uri;
    }
    // The document's text, with the value "RAW" of doc["extras"] replaced by `rawExtras`
    // (JSON text nlohmann could not build or dump without deep recursion).
    std::string text(int indent) const {
        std::string js = doc.dump(indent);
        if (!rawExtras.empty()) {
            const std::string placeholder =
                indent < 0 ? "\"extras\":\"RAW\"" : "\"extras\": \"RAW\"";
            const size_t at = js.find(placeholder);
            EXPECT_NE(at, std::string::npos);
            js.replace(at, placeholder.size(), "\"extras\":" + rawExtras);
        }
        return js;
    }
    fs::path writeDataUri(const TempDir& dir, const std::string& name) {
        finishBuffer("data:application/octet-stream;base64," + base64(bin));
        return dir.write(name, text(1));
    }
    fs::path writeExternal(const TempDir& dir, const std::string& name, const std::string& binName,
                           bool writeBin = true) {
        finishBuffer(binName);
        if (writeBin)
            dir.write(binName, bin);
        return dir.write(name, doc.dump(1));
    }
    std::string glb() {
        finishBuffer("");
        std::string js = text(-1);
        while (js.size() % 4 != 0)
            js.push_back(' ');
        while (bin.size() % 4 != 0)
            bin.push_back('\0');
        std::string out;
        const auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
        u32(0x46546C67);
        u32(2);
        u32(static_cast<uint32_t>(12 + 8 + js.size() + 8 + bin.size()));
        u32(static_cast<uint32_t>(js.size()));
        u32(0x4E4F534A);
        out += js;
        u32(static_cast<uint32_t>(bin.size()));
        u32(0x004E4942);
        out += bin;
        return out;
    }
};

// A one-triangle scene with the given positions and indices, for the bad-input tests.
inline GltfBuilder triangleScene(const std::vector<float>& positions,
                                 const std::vector<uint32_t>& indices) {
    GltfBuilder b;
    const int pos = b.addVec3(positions);
    json prim = {{"attributes", {{"POSITION", pos}}}};
    if (!indices.empty())
        prim["indices"] = b.add(indices, kUInt, 1, "SCALAR");
    b.doc["meshes"] = json::array({{{"primitives", json::array({prim})}}});
    b.doc["nodes"] = json::array({{{"mesh", 0}}});
    b.doc["scenes"] = json::array({{{"nodes", {0}}}});
    b.doc["scene"] = 0;
    return b;
}

// What spdlog's default logger writes while this lives ("warning: text" lines), kept off the
// test log; the previous logger comes back afterwards.
class CapturedLog {
  public:
    CapturedLog() : m_previous(spdlog::default_logger()) {
        auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(m_stream);
        sink->set_pattern("%l: %v");
        auto logger = std::make_shared<spdlog::logger>("captured", sink);
        logger->set_level(spdlog::level::info);
        spdlog::set_default_logger(logger);
    }
    ~CapturedLog() { spdlog::set_default_logger(m_previous); }
    CapturedLog(const CapturedLog&) = delete;
    CapturedLog& operator=(const CapturedLog&) = delete;

    std::string text() const { return m_stream.str(); }
    // How many lines contain `word`.
    size_t linesWith(std::string_view word) const {
        std::istringstream in(m_stream.str());
        size_t count = 0;
        for (std::string line; std::getline(in, line);)
            count += line.find(word) != std::string::npos ? 1 : 0;
        return count;
    }

  private:
    std::ostringstream m_stream;
    std::shared_ptr<spdlog::logger> m_previous;
};

}  // namespace svogi::test
