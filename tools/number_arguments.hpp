#pragma once
// The check every floating-point option of the command line takes before CLI11 converts it:
// CLI11 reads "1e39", "inf" and "nan" into a float without a word (infinity or NaN), which
// the settings' own range checks then let through or misreport. A value that is not a finite
// number a float holds is a usage error (exit code 2), named with its option.

#include <string>

namespace CLI {
class Validator;
}  // namespace CLI

namespace svogi::tools {

/// Empty when `text` is not a number (CLI11's conversion then reports it) or is a finite
/// number of float range; otherwise why not: "... is not a finite number", "... is out of
/// range".
std::string finiteFloatProblem(const std::string& text);

/// A CLI11 check built on finiteFloatProblem, for `->check(finiteFloat())`.
const CLI::Validator& finiteFloat();

}  // namespace svogi::tools
