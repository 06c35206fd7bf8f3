#include "core/stderr_capture.hpp"

#include <unistd.h>
#include <cstdio>
#include <cstdlib>

namespace svogi {

StderrCapture::StderrCapture() {
    char name[] = "/tmp/svogi-stderr-XXXXXX";
    m_captured = mkstemp(name);
    if (m_captured < 0)
        return;  // no capture: the library's text goes to stderr as before
    unlink(name);
    std::fflush(stderr);
    m_saved = dup(2);
    if (m_saved < 0 || dup2(m_captured, 2) < 0) {
        if (m_saved >= 0)
            close(m_saved);
        close(m_captured);
        m_saved = m_captured = -1;
    }
}

StderrCapture::~StderrCapture() {
    text();
}

std::string StderrCapture::text() {
    if (m_saved < 0)
        return {};
    std::fflush(stderr);
    dup2(m_saved, 2);
    close(m_saved);
    m_saved = -1;
    std::string out;
    char buffer[4096];
    if (lseek(m_captured, 0, SEEK_SET) == 0) {
        ssize_t n = 0;
        while (out.size() < 65536 && (n = read(m_captured, buffer, sizeof(buffer))) > 0)
            out.append(buffer, static_cast<size_t>(n));
    }
    close(m_captured);
    m_captured = -1;
    return out;
}

}  // namespace svogi
