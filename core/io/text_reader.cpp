#include "core/io/text_reader.hpp"

#include "core/printable_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace svogi {

TextReader::TextReader(std::string path, std::string_view text, int firstLine)
    : m_path(std::move(path)), m_text(text), m_posLine(firstLine), m_line(firstLine - 1) {
    // A UTF-8 byte order mark (some Windows exporters write one) is not part of the first line.
    if (m_text.starts_with("\xEF\xBB\xBF"))
        m_pos = 3;
}

bool TextReader::nextLine(std::string_view& line) {
    if (m_pos >= m_text.size())
        return false;
    const size_t end = m_text.find('\n', m_pos);
    const size_t stop = end == std::string_view::npos ? m_text.size() : end;
    line = m_text.substr(m_pos, stop - m_pos);
    if (!line.empty() && line.back() == '\r')
        line.remove_suffix(1);
    m_line = m_posLine;
    if (end == std::string_view::npos) {
        m_pos = m_text.size();
    } else {
        m_pos = end + 1;
        ++m_posLine;
    }
    return true;
}

bool TextReader::nextToken(std::string_view& token) {
    while (m_pos < m_text.size() && (m_text[m_pos] == '\n' || isBlank(m_text[m_pos]))) {
        if (m_text[m_pos] == '\n')
            ++m_posLine;
        ++m_pos;
    }
    if (m_pos >= m_text.size())
        return false;
    const size_t start = m_pos;
    while (m_pos < m_text.size() && m_text[m_pos] != '\n' && !isBlank(m_text[m_pos]))
        ++m_pos;
    token = m_text.substr(start, m_pos - start);
    m_line = m_posLine;
    return true;
}

void TextReader::fail(const std::string& message) const {
    // The quoting sites shorten what they quote; this keeps a site that forgot from printing
    // a binary file's control bytes.
    throw Error(loc(), printableText(message, message.size()));
}

namespace {

std::string_view withoutPlus(std::string_view token) {
    // from_chars does not take a leading '+', which some writers emit.
    if (token.size() > 1 && token[0] == '+' && token[1] != '-')
        token.remove_prefix(1);
    return token;
}

}  // namespace

double TextReader::parseDouble(std::string_view token) const {
    const std::string_view t = withoutPlus(token);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range && end == t.data() + t.size()) {
        // Beyond double's range: strtod gives +-HUGE_VAL for too large (reported later as
        // non-finite where it matters) and 0 or a denormal for too small.
        return std::strtod(std::string(t).c_str(), nullptr);
    }
    if (ec != std::errc() || end != t.data() + t.size() || t.empty())
        fail(fmt::format("malformed number '{}'", printableText(token)));
    return value;
}

float TextReader::parseFloat(std::string_view token) const {
    return toFloat(parseDouble(token));
}

int64_t TextReader::parseInt(std::string_view token) const {
    const std::string_view t = withoutPlus(token);
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range)
        fail(fmt::format("integer '{}' is out of range", printableText(token)));
    if (ec != std::errc() || end != t.data() + t.size() || t.empty())
        fail(fmt::format("malformed integer '{}'", printableText(token)));
    return value;
}

void splitTokens(std::string_view line, std::vector<std::string_view>& tokens) {
    tokens.clear();
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i]))
            ++i;
        const size_t start = i;
        while (i < line.size() && !isBlank(line[i]))
            ++i;
        if (i > start)
            tokens.push_back(line.substr(start, i - start));
    }
}

std::string_view trimBlanks(std::string_view text) {
    while (!text.empty() && isBlank(text.front()))
        text.remove_prefix(1);
    while (!text.empty() && isBlank(text.back()))
        text.remove_suffix(1);
    return text;
}

std::string_view stripComment(std::string_view line, char marker) {
    const size_t hash = line.find(marker);
    if (hash != std::string_view::npos)
        line = line.substr(0, hash);
    return trimBlanks(line);
}

float toFloat(double value) {
    constexpr double kMax = std::numeric_limits<float>::max();
    if (value > kMax)
        return std::numeric_limits<float>::infinity();
    if (value < -kMax)
        return -std::numeric_limits<float>::infinity();
    return static_cast<float>(value);  // NaN stays NaN, in-range values round
}

}  // namespace svogi
