#include "core/io/load_common.hpp"

#include "core/error.hpp"
#include "core/scene/geometry_audit.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>

namespace svogi {

std::optional<std::string> whyNotAnInputFile(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (status.type() == std::filesystem::file_type::not_found)
        return "file not found";
    if (ec)
        return fmt::format("cannot be examined: {}", ec.message());
    if (std::filesystem::is_directory(status))
        return "is a directory, not a file";
    // A device (/dev/zero, a terminal) never ends or blocks; pipes are read to their end.
    if (std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status))
        return "is a device, not a file";
    return std::nullopt;
}

std::string readInputFile(const std::filesystem::path& path) {
    const FileLoc loc{path.string()};
    if (const auto why = whyNotAnInputFile(path))
        throw Error(loc, *why);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(loc, "cannot open file for reading");
    std::string bytes;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size > 0) {
        bytes.resize(static_cast<size_t>(size));
        in.read(bytes.data(), size);
    } else {
        // Not a regular file (a pipe, say): its size is unknown until it has been read.
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    if (in.bad() || (size > 0 && in.gcount() != size))
        throw Error(loc, "read error");
    return bytes;
}

Material makeDefaultMaterial(const std::string& name) {
    Material m;
    m.name = name;
    return m;
}

void finishScene(Scene& scene) {
    std::erase_if(scene.meshes, [](const Mesh& m) { return m.indices.empty(); });
    scene.validate();
    checkGeometry(scene, auditGeometry(scene));
    for (Mesh& mesh : scene.meshes)
        if (mesh.normals.empty())
            computeVertexNormals(mesh);
}

}  // namespace svogi
