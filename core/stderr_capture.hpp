#pragma once
// What a third-party library writes to stderr itself, kept out of the user's terminal: libpng
// (under OpenImageIO) prints "libpng error: ..." for a corrupt PNG before OpenImageIO hands
// the same cause back as an error string, which would make svogi's one error line two.

#include <string>

namespace svogi {

/// While alive, file descriptor 2 goes to a temporary file; text() ends the capture and
/// returns what was written (the destructor restores stderr if text() was not called). Only
/// for short library calls on the main thread: anything else written to stderr meanwhile is
/// captured too.
class StderrCapture {
  public:
    StderrCapture();
    ~StderrCapture();
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;

    /// Restores stderr and returns what the capture received (empty when it could not start).
    std::string text();

  private:
    int m_saved = -1;     // the original stderr, duplicated
    int m_captured = -1;  // the temporary file
};

}  // namespace svogi
