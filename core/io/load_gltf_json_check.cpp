#include "core/io/load_gltf_json_check.hpp"

#include "core/printable_text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <string>

namespace svogi {

namespace {

using json = nlohmann::json;

// nlohmann's SAX parser is iterative, so it can read any depth; this handler only counts.
class NestingCounter {
  public:
    bool null() { return true; }
    bool boolean(bool) { return true; }
    bool number_integer(json::number_integer_t) { return true; }
    bool number_unsigned(json::number_unsigned_t) { return true; }
    bool number_float(json::number_float_t, const json::string_t&) { return true; }
    bool string(json::string_t&) { return true; }
    bool binary(json::binary_t&) { return true; }
    bool key(json::string_t&) { return true; }
    bool start_object(size_t) { return open(); }
    bool start_array(size_t) { return open(); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool parse_error(size_t byte, const std::string&, const nlohmann::detail::exception& e) {
        m_errorByte = byte;
        m_error = e.what();
        return false;
    }

    size_t deepest() const { return m_deepest; }
    const std::optional<std::string>& error() const { return m_error; }
    size_t errorByte() const { return m_errorByte; }

  private:
    bool open() {
        m_deepest = std::max(m_deepest, ++m_depth);
        return true;
    }
    bool close() {
        --m_depth;
        return true;
    }

    size_t m_depth = 0;
    size_t m_deepest = 0;
    std::optional<std::string> m_error;
    size_t m_errorByte = 0;
};

// nlohmann's text without its "[json.exception.parse_error.101] parse error at line 1,
// column 7: " prefix: the plain cause, and where it is as "line 1, column 7" when it says so.
std::string plainCause(std::string text, std::string& where) {
    if (text.starts_with("[json.exception.")) {
        const size_t close = text.find("] ");
        if (close != std::string::npos)
            text.erase(0, close + 2);
    }
    constexpr std::string_view kAt = "parse error at ";
    if (text.starts_with(kAt)) {
        const size_t colon = text.find(": ");
        if (colon != std::string::npos) {
            where = text.substr(kAt.size(), colon - kAt.size());
            text.erase(0, colon + 2);
        }
    } else if (text.starts_with("parse error: ")) {
        text.erase(0, 13);
    }
    return text;
}

}  // namespace

void checkGltfJson(const FileLoc& loc, std::string_view text, size_t maxNesting) {
    NestingCounter counter;
    const bool ok = json::sax_parse(text.begin(), text.end(), &counter);
    if (counter.deepest() > maxNesting)
        throw Error(loc, fmt::format("the JSON nests arrays and objects {} deep; svogi reads at "
                                     "most {} (glTF itself needs about 10)",
                                     counter.deepest(), maxNesting));
    if (counter.error()) {
        std::string where;
        const std::string cause = plainCause(*counter.error(), where);
        throw Error(
            loc, fmt::format("not valid JSON at byte {}{}: {}", counter.errorByte(),
                             where.empty() ? "" : " (" + where + ")", printableText(cause, 200)));
    }
    if (!ok)
        throw Error(loc, "not valid JSON");
}

}  // namespace svogi
