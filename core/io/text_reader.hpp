#pragma once
// Line-based reading of a text input file held in memory (OBJ, MTL, OFF, the PLY header and
// ASCII PLY data), counting lines so that every parse error names "path:line".

#include "core/error.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace svogi {

class TextReader {
  public:
    /// `text` must outlive the reader. `firstLine` is the number of the first line of `text`.
    TextReader(std::string path, std::string_view text, int firstLine = 1);

    /// The next line without its end-of-line characters ("\n" or "\r\n"); false at the end.
    bool nextLine(std::string_view& line);
    /// The next blank-separated token, across line ends; false at the end of the text.
    bool nextToken(std::string_view& token);

    /// Number of the line last read (0 before the first).
    int line() const { return m_line; }
    /// The bytes not read yet.
    std::string_view rest() const { return m_text.substr(m_pos); }
    const std::string& path() const { return m_path; }
    FileLoc loc() const { return FileLoc{m_path, m_line}; }
    /// Throws Error("path:line: message").
    [[noreturn]] void fail(const std::string& message) const;

    /// A whole token as a number; throws Error("path:line: malformed number '...'") otherwise.
    /// Floats accept nan and inf (Scene::validate rejects them as positions, with a reason).
    float parseFloat(std::string_view token) const;
    double parseDouble(std::string_view token) const;
    int64_t parseInt(std::string_view token) const;

  private:
    std::string m_path;
    std::string_view m_text;
    size_t m_pos = 0;
    int m_posLine;  // line that m_pos is on
    int m_line;     // line of the last line or token returned
};

/// Blank characters as OBJ, OFF and PLY understand them.
inline bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
/// Splits `line` at blanks into `tokens` (cleared first).
void splitTokens(std::string_view line, std::vector<std::string_view>& tokens);
/// `line` up to a `marker` comment, without leading and trailing blanks.
std::string_view stripComment(std::string_view line, char marker = '#');
/// `text` without leading and trailing blanks.
std::string_view trimBlanks(std::string_view text);

/// A double as float: values beyond float's range become +-inf (not undefined behaviour).
float toFloat(double value);

}  // namespace svogi
