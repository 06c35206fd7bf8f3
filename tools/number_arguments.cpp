#include "tools/number_arguments.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace svogi::tools {

std::string finiteFloatProblem(const std::string& text) {
    char* end = nullptr;
    const long double value = std::strtold(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size())
        return {};
    if (!std::isfinite(value))
        return fmt::format("{} is not a finite number", text);
    if (std::fabs(value) > static_cast<long double>(std::numeric_limits<float>::max()))
        return fmt::format("{} is out of range (a float holds at most {:.3g})", text,
                           std::numeric_limits<float>::max());
    return {};
}

const CLI::Validator& finiteFloat() {
    static const CLI::Validator validator(
        [](std::string& text) { return finiteFloatProblem(text); }, "", "FINITE");
    return validator;
}

}  // namespace svogi::tools
