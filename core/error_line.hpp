#pragma once
// An error as the one line every front end shows (docs/usage.md, "Errors and exit codes"): the
// command line after "svogi: error: ", the Python module as svogi.Error's text.

#include <string>

namespace svogi {

/// `text` without its trailing line breaks, each inner one a space: library text may hold line
/// breaks, and an error stays one line.
inline std::string errorLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
    for (char& c : text)
        if (c == '\n' || c == '\r')
            c = ' ';
    return text;
}

}  // namespace svogi
