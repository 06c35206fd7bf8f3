#include "core/output_files.hpp"

#include "core/error.hpp"
#include "core/scene/scene.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

namespace fs = std::filesystem;

namespace svogi {

fs::path resolvedPath(const fs::path& path) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    if (ec)
        return path.lexically_normal();
    const fs::path resolved = fs::weakly_canonical(absolute, ec);
    return ec ? absolute.lexically_normal() : resolved;
}

namespace {

std::string errnoText() {
    return std::strerror(errno);
}

Error writeError(const fs::path& target, const std::string& what) {
    return Error(FileLoc{target.string()}, fmt::format("cannot write: {}", what));
}

bool isInside(const fs::path& file, const fs::path& folder) {
    auto f = file.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f)
        if (f == file.end() || *f != *d)
            return false;
    return true;
}

// An existing target that is not a regular file (a device, a pipe): written in place.
bool isDevice(const fs::path& resolved) {
    std::error_code ec;
    const fs::file_status s = fs::status(resolved, ec);
    return !ec && fs::exists(s) && !fs::is_regular_file(s) && !fs::is_directory(s);
}

void writeAll(int fd, std::string_view bytes, const fs::path& target) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR)
                continue;
            throw writeError(target, errnoText());
        }
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
}

// The mode a new output gets: the old file's, or what the umask allows.
mode_t outputMode(const fs::path& resolvedTarget) {
    struct stat s {};
    if (::stat(resolvedTarget.c_str(), &s) == 0 && S_ISREG(s.st_mode))
        return s.st_mode & 07777;
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

// A new, empty temporary "FOLDER/.NAME.svogi-XXXXXX.EXT", named after the target as given (a
// library that writes by path picks the format from its extension).
fs::path createTemporary(const fs::path& folder, const fs::path& target, int& fd) {
    const std::string ext = target.extension().string();
    std::string name =
        (folder / fmt::format(".{}.svogi-XXXXXX{}", target.stem().string(), ext)).string();
    fd = ::mkstemps(name.data(), static_cast<int>(ext.size()));
    if (fd < 0)
        throw writeError(target, fmt::format("cannot create a temporary file in {}: {}",
                                             folder.string(), errnoText()));
    return name;
}

void syncAndClose(int fd, const fs::path& target) {
    if (::fsync(fd) != 0) {
        const std::string cause = errnoText();
        ::close(fd);
        throw writeError(target, cause);
    }
    if (::close(fd) != 0)
        throw writeError(target, errnoText());
}

std::string readBytes(const fs::path& path, const fs::path& target) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad())
        throw writeError(target, "cannot read back the temporary file");
    return bytes;
}

}  // namespace

void OutputPlan::addInput(const fs::path& path) {
    std::error_code ec;
    if (!path.empty() && fs::exists(path, ec))
        m_inputs.push_back(path);
}

void OutputPlan::addInputs(const Scene& scene) {
    addInput(scene.source);
    for (const Texture& t : scene.textures)
        addInput(t.source);
}

void OutputPlan::addOutputFile(const std::string& option, const fs::path& path) {
    m_outputs.push_back({option, path, false});
}

void OutputPlan::addOutputFolder(const std::string& option, const fs::path& path) {
    m_outputs.push_back({option, path, true});
}

void OutputPlan::check() const {
    std::vector<fs::path> inputs;
    for (const fs::path& p : m_inputs)
        inputs.push_back(resolvedPath(p));
    std::vector<fs::path> outputs;
    for (const Output& o : m_outputs) {
        const std::string shown = fmt::format("{} {}", o.option, o.path.string());
        SVOGI_CHECK(!o.path.empty(), "{}: the path is empty", o.option);
        const fs::path resolved = resolvedPath(o.path);
        std::error_code ec;
        const bool isFolder = fs::is_directory(resolved, ec);
        if (o.folder) {
            SVOGI_CHECK(isFolder || !fs::exists(resolved, ec), "{}: exists and is not a folder",
                        shown);
        } else {
            SVOGI_CHECK(!isFolder, "{}: is a folder, not a file", shown);
            SVOGI_CHECK(resolved.has_filename(), "{}: names no file", shown);
        }
        // Missing folders are made when the files are written: what exists must be a folder.
        fs::path existing = resolved.parent_path();
        while (!fs::exists(existing, ec) && existing != existing.parent_path())
            existing = existing.parent_path();
        SVOGI_CHECK(fs::is_directory(existing, ec), "{}: {} is not a folder", shown,
                    existing.string());
        SVOGI_CHECK(::access(existing.c_str(), W_OK) == 0, "{}: the folder {} is not writable",
                    shown, existing.string());
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            SVOGI_CHECK(resolved != inputs[i],
                        "{}: is the input file {}; refusing to overwrite an input", shown,
                        m_inputs[i].string());
            SVOGI_CHECK(!o.folder || !isInside(inputs[i], resolved),
                        "{}: holds the input file {}; write to another folder", shown,
                        m_inputs[i].string());
        }
        for (std::size_t j = 0; j < outputs.size(); ++j) {
            const Output& other = m_outputs[j];
            SVOGI_CHECK(resolved != outputs[j], "{}: is also the output of {} {}", shown,
                        other.option, other.path.string());
            SVOGI_CHECK(!(other.folder && isInside(resolved, outputs[j])) &&
                            !(o.folder && isInside(outputs[j], resolved)),
                        "{} and {} {}: one output is inside the other", shown, other.option,
                        other.path.string());
        }
        outputs.push_back(resolved);
    }
}

OutputFiles::~OutputFiles() {
    if (m_committed)
        return;
    std::error_code ec;
    for (const Pending& p : m_pending)
        if (!p.temporary.empty())
            fs::remove(p.temporary, ec);
    for (const fs::path& folder : m_workFolders)
        fs::remove_all(folder, ec);
    for (auto it = m_createdFolders.rbegin(); it != m_createdFolders.rend(); ++it)
        fs::remove(*it, ec);  // fails, as wanted, when something else is in it
}

void OutputFiles::write(const fs::path& target, std::string_view bytes) {
    SVOGI_CHECK(!m_committed, "{}: written after commit()", target.string());
    const fs::path resolved = resolvedPath(target);
    if (isDevice(resolved)) {
        m_pending.push_back({target, {}, std::string(bytes)});
        return;
    }
    createFolder(resolved.parent_path());
    int fd = -1;
    Pending p{target, createTemporary(resolved.parent_path(), target, fd), {}};
    m_pending.push_back(p);  // from here on, the destructor removes it
    try {
        writeAll(fd, bytes, target);
        if (::fchmod(fd, outputMode(resolved)) != 0)
            throw writeError(target, errnoText());
    } catch (...) {
        ::close(fd);
        throw;
    }
    syncAndClose(fd, target);
}

void OutputFiles::writeWith(const fs::path& target,
                            const std::function<void(const fs::path&)>& writeTo) {
    SVOGI_CHECK(!m_committed, "{}: written after commit()", target.string());
    const fs::path resolved = resolvedPath(target);
    const bool device = isDevice(resolved);
    // A device's bytes are made in the temporary folder, then kept for commit().
    const fs::path folder = device ? fs::temp_directory_path() : resolved.parent_path();
    createFolder(folder);
    int fd = -1;
    const fs::path temporary = createTemporary(folder, target, fd);
    m_pending.push_back({target, temporary, {}});
    syncAndClose(fd, target);
    try {
        writeTo(temporary);
    } catch (const Error& e) {  // the library named the temporary: name the target
        throw Error(FileLoc{target.string()}, e.message());
    }
    fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw writeError(target, errnoText());
    if (!device && ::fchmod(fd, outputMode(resolved)) != 0) {
        ::close(fd);
        throw writeError(target, errnoText());
    }
    syncAndClose(fd, target);
    if (device) {
        m_pending.back().deviceBytes = readBytes(temporary, target);
        std::error_code ec;
        fs::remove(temporary, ec);
        m_pending.back().temporary.clear();
    }
}

void OutputFiles::createFolder(const fs::path& folder) {
    std::vector<fs::path> missing;
    for (fs::path p = resolvedPath(folder); !p.empty() && !fs::exists(p); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path())
            break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        std::error_code ec;
        fs::create_directory(*it, ec);
        if (ec)
            throw Error(FileLoc{folder.string()},
                        fmt::format("cannot make the folder: {}", ec.message()));
        m_createdFolders.push_back(*it);
    }
}

void OutputFiles::createWorkFolder(const fs::path& folder) {
    const std::size_t before = m_createdFolders.size();
    createFolder(folder);
    if (m_createdFolders.size() > before)  // the outermost folder this call made
        m_workFolders.push_back(m_createdFolders[before]);
}

void OutputFiles::commit() {
    SVOGI_CHECK(!m_committed, "the outputs were committed twice");
    for (const Pending& p : m_pending) {
        if (!p.temporary.empty())
            continue;
        const int fd = ::open(resolvedPath(p.target).c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0)
            throw writeError(p.target, errnoText());
        try {
            writeAll(fd, p.deviceBytes, p.target);
        } catch (...) {
            ::close(fd);
            throw;
        }
        if (::close(fd) != 0)
            throw writeError(p.target, errnoText());
    }
    for (Pending& p : m_pending) {
        if (p.temporary.empty())
            continue;
        std::error_code ec;
        fs::rename(p.temporary, resolvedPath(p.target), ec);
        if (ec)
            throw writeError(p.target, ec.message());
        p.temporary.clear();
    }
    m_committed = true;
}

void writeFileAtomically(const fs::path& target, std::string_view bytes) {
    OutputFiles files;
    files.write(target, bytes);
    files.commit();
}

}  // namespace svogi
