#pragma once
// The files a command writes, and the rules it keeps for them (docs/usage.md, "Outputs"):
// - OutputPlan checks every output path before any work: each one distinct from the others and
//   from every input (compared resolved: "./a.obj", "a.obj" and a link to it are one file), and
//   no file stands where a folder is needed. Missing folders are made, for every output alike.
// - OutputFiles makes the missing folders, writes each file to a temporary name in its
//   target's folder, checking every write, sync and close, and renames them all over their
//   targets in commit(): a run that fails before commit() leaves every target as it was, no
//   temporary behind, and none of the folders it made that are still empty.
// A target that exists and is not a regular file (a device such as /dev/full or /dev/stdout, a
// pipe) cannot be renamed over: its bytes are written into it at commit(), checked the same way.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace svogi {

struct Scene;

/// The path as it is compared: absolute, lexically normal, links resolved as far as it exists.
std::filesystem::path resolvedPath(const std::filesystem::path& path);

class OutputPlan {
  public:
    /// A file the command reads. Names that are not files (a built-in scene) are ignored.
    void addInput(const std::filesystem::path& path);
    /// The files a loaded scene came from (the scene file, its textures).
    void addInputs(const Scene& scene);
    /// A file the command writes; `option` names it in errors ("--out").
    void addOutputFile(const std::string& option, const std::filesystem::path& path);
    /// A folder the command writes files into (made when missing).
    void addOutputFolder(const std::string& option, const std::filesystem::path& path);
    /// Throws svogi::Error naming the option, the path and the rule it breaks.
    void check() const;

  private:
    struct Output {
        std::string option;
        std::filesystem::path path;
        bool folder = false;
    };
    std::vector<std::filesystem::path> m_inputs;
    std::vector<Output> m_outputs;
};

class OutputFiles {
  public:
    OutputFiles() = default;
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;
    /// Removes the temporaries not committed, and the folders made for them that are empty.
    ~OutputFiles();

    /// Writes `bytes` to a temporary for `target` now (making its folder); throws svogi::Error
    /// naming `target` and the cause ("No space left on device").
    void write(const std::filesystem::path& target, std::string_view bytes);
    /// For a library that writes by path (OpenVDB): `writeTo` writes the file at the temporary
    /// path it is given (which keeps the target's extension) and checks what it wrote.
    void writeWith(const std::filesystem::path& target,
                   const std::function<void(const std::filesystem::path&)>& writeTo);
    /// Makes `folder` (and its missing parents) for files to come; those made are removed
    /// again when the run fails before commit() and they are empty.
    void createFolder(const std::filesystem::path& folder);
    /// The same for a folder that other code fills as it works (validate --images): when this
    /// run made it and fails before commit(), it is removed with everything in it.
    void createWorkFolder(const std::filesystem::path& folder);
    /// Puts every file in place: devices written first, then each temporary renamed over its
    /// target. Throws naming the file that failed.
    void commit();

  private:
    struct Pending {
        std::filesystem::path target;     // as given, for messages
        std::filesystem::path temporary;  // empty for a device target
        std::string deviceBytes;          // what a device target gets at commit()
    };
    std::vector<Pending> m_pending;
    std::vector<std::filesystem::path> m_createdFolders;
    std::vector<std::filesystem::path> m_workFolders;  // made by this run, removed whole
    bool m_committed = false;
};

/// One file, written as OutputFiles writes it and committed at once.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace svogi
