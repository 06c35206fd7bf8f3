#include "core/error.hpp"

namespace svogi {

std::string FileLoc::toString() const {
    return line > 0 ? fmt::format("{}:{}", path, line) : path;
}

Error::Error(const std::string& message, std::source_location where)
    : std::runtime_error(message), m_message(message), m_where(where) {}

Error::Error(FileLoc input, const std::string& message, std::source_location where)
    : std::runtime_error(fmt::format("{}: {}", input.toString(), message)),
      m_message(message),
      m_input(std::move(input)),
      m_where(where) {}

std::string Error::developerDetail() const {
    std::string detail = fmt::format("{}:{}", m_where.file_name(), m_where.line());
    if (!m_failedCheck.empty())
        detail += fmt::format(" (check failed: {})", m_failedCheck);
    return detail;
}

namespace detail {
void failCheck(std::source_location where, const char* condition, const std::string& message) {
    // A check without a message is an internal invariant: its condition is all there is to say.
    Error error(
        message.empty() ? fmt::format("internal error: check failed: {}", condition) : message,
        where);
    error.m_failedCheck = condition;
    throw error;
}
}  // namespace detail

}  // namespace svogi
