#pragma once
// The one error type of svogi. Thrown anywhere, caught once in main (pbrt's FileLoc,
// Falcor's FALCOR_THROW): it carries where in svogi's source it was raised and, for
// problems in an input file, which file (and line, where known).

#include <fmt/format.h>

#include <optional>
#include <source_location>
#include <stdexcept>
#include <string>

namespace svogi {

/// A position in an input file (scene, mesh, shader). line = 0 when unknown.
struct FileLoc {
    std::string path;
    int line = 0;
    /// "path" or "path:line".
    std::string toString() const;
};

namespace detail {
[[noreturn]] void failCheck(std::source_location where, const char* condition,
                            const std::string& message);
}  // namespace detail

class Error : public std::runtime_error {
  public:
    /// An error in svogi's own state or arguments.
    explicit Error(const std::string& message,
                   std::source_location where = std::source_location::current());
    /// An error in an input file; what() reads "path[:line]: message".
    Error(FileLoc input, const std::string& message,
          std::source_location where = std::source_location::current());

    /// The problem, without the file prefix.
    const std::string& message() const { return m_message; }
    const std::optional<FileLoc>& input() const { return m_input; }
    const std::source_location& where() const { return m_where; }
    /// For an SVOGI_CHECK that failed: the condition's source text (empty otherwise). It is for
    /// developers, so it is not part of what(); the program prints it only with -v.
    const std::string& failedCheck() const { return m_failedCheck; }
    /// "file:line (check failed: condition)": where in svogi's source this was raised.
    std::string developerDetail() const;

  private:
    friend void detail::failCheck(std::source_location, const char*, const std::string&);

    std::string m_message;
    std::optional<FileLoc> m_input;
    std::source_location m_where;
    std::string m_failedCheck;
};

namespace detail {
template <typename A, typename B>
[[noreturn]] void failCheckEq(std::source_location where, const char* expression, const A& a,
                              const B& b) {
    failCheck(where, expression, fmt::format("{} != {}", a, b));
}
}  // namespace detail

}  // namespace svogi

/// Runtime check: throws svogi::Error with the formatted message when cond is false.
#define SVOGI_CHECK(cond, ...)                                                 \
    do {                                                                       \
        if (!(cond)) [[unlikely]]                                              \
            ::svogi::detail::failCheck(std::source_location::current(), #cond, \
                                       ::fmt::format(__VA_ARGS__));            \
    } while (false)

/// Invariant check that prints both values when they differ.
#define SVOGI_CHECK_EQ(a, b)                                                            \
    do {                                                                                \
        const auto& svogiCheckA_ = (a);                                                 \
        const auto& svogiCheckB_ = (b);                                                 \
        if (!(svogiCheckA_ == svogiCheckB_)) [[unlikely]]                               \
            ::svogi::detail::failCheckEq(std::source_location::current(), #a " == " #b, \
                                         svogiCheckA_, svogiCheckB_);                   \
    } while (false)
