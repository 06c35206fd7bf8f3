// PLY (Turk's polygon file format), ASCII and binary in either byte order: the vertex element
// (x y z, optional nx ny nz, optional u v / s t / texture_u texture_v) and the face element
// (a list property vertex_indices or vertex_index); every other element and property is
// skipped by its declared type. Polygons are fan-triangulated; texture coordinates are
// flipped to glTF's convention (v = 0 at the top of the image).

#include "core/error.hpp"
#include "core/io/load_common.hpp"
#include "core/io/scene_loader.hpp"
#include "core/io/text_reader.hpp"
#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace svogi {

namespace {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };
enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<PlyType> parseType(std::string_view name) {
    if (name == "char" || name == "int8")
        return PlyType::Int8;
    if (name == "uchar" || name == "uint8")
        return PlyType::UInt8;
    if (name == "short" || name == "int16")
        return PlyType::Int16;
    if (name == "ushort" || name == "uint16")
        return PlyType::UInt16;
    if (name == "int" || name == "int32")
        return PlyType::Int32;
    if (name == "uint" || name == "uint32")
        return PlyType::UInt32;
    if (name == "float" || name == "float32")
        return PlyType::Float32;
    if (name == "double" || name == "float64")
        return PlyType::Float64;
    return std::nullopt;
}

size_t sizeOf(PlyType type) {
    switch (type) {
        case PlyType::Int8:
        case PlyType::UInt8:
            return 1;
        case PlyType::Int16:
        case PlyType::UInt16:
            return 2;
        case PlyType::Int32:
        case PlyType::UInt32:
        case PlyType::Float32:
            return 4;
        case PlyType::Float64:
            return 8;
    }
    return 1;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool isList = false;
    PlyType countType = PlyType::UInt8;
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> properties;
};

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    int dataLine = 0;  // line number of the first line after end_header (ASCII data)
};

PlyHeader parseHeader(TextReader& reader) {
    PlyHeader header;
    std::string_view line;
    std::vector<std::string_view> tokens;
    if (!reader.nextLine(line) || trimBlanks(line) != "ply")
        reader.fail("not a PLY file (the first line must be 'ply')");
    bool haveFormat = false;
    while (true) {
        if (!reader.nextLine(line))
            reader.fail("the header has no 'end_header' line");
        splitTokens(line, tokens);
        if (tokens.empty())
            continue;
        const std::string_view key = tokens[0];
        if (key == "end_header")
            break;
        if (key == "comment" || key == "obj_info")
            continue;
        if (key == "format") {
            if (tokens.size() != 3 || tokens[2] != "1.0")
                reader.fail(
                    fmt::format("unsupported format line '{}'", printableText(trimBlanks(line))));
            if (tokens[1] == "ascii") {
                header.format = PlyFormat::Ascii;
            } else if (tokens[1] == "binary_little_endian") {
                header.format = PlyFormat::BinaryLittleEndian;
            } else if (tokens[1] == "binary_big_endian") {
                header.format = PlyFormat::BinaryBigEndian;
            } else {
                reader.fail(fmt::format("unknown format '{}'", printableText(tokens[1])));
            }
            haveFormat = true;
        } else if (key == "element") {
            if (tokens.size() != 3)
                reader.fail("'element' needs a name and a count");
            const int64_t count = reader.parseInt(tokens[2]);
            if (count < 0)
                reader.fail(fmt::format("negative element count {}", count));
            header.elements.push_back(
                PlyElement{std::string(tokens[1]), static_cast<uint64_t>(count), {}});
        } else if (key == "property") {
            if (header.elements.empty())
                reader.fail("'property' before any 'element'");
            PlyProperty p;
            const auto typeOf = [&](std::string_view name) {
                const std::optional<PlyType> t = parseType(name);
                if (!t)
                    reader.fail(fmt::format("unknown property type '{}'", printableText(name)));
                return *t;
            };
            if (tokens.size() == 5 && tokens[1] == "list") {
                p.isList = true;
                p.countType = typeOf(tokens[2]);
                p.type = typeOf(tokens[3]);
                p.name = tokens[4];
                if (p.countType == PlyType::Float32 || p.countType == PlyType::Float64)
                    reader.fail("a list count must have an integer type");
            } else if (tokens.size() == 3) {
                p.type = typeOf(tokens[1]);
                p.name = tokens[2];
            } else {
                reader.fail(
                    fmt::format("malformed property line '{}'", printableText(trimBlanks(line))));
            }
            header.elements.back().properties.push_back(std::move(p));
        } else {
            reader.fail(fmt::format("unknown header keyword '{}'", printableText(key)));
        }
    }
    if (!haveFormat)
        reader.fail("the header has no 'format' line");
    header.dataLine = reader.line() + 1;
    return header;
}

// Reads the values of the data section one at a time, in the file's encoding, and never
// past its end.
class PlyDataReader {
  public:
    PlyDataReader(const std::string& path, std::string_view data, PlyFormat format, int firstLine)
        : m_path(path), m_data(data), m_format(format), m_text(path, data, firstLine) {}

    /// Which record is being read, for error messages.
    void setContext(const PlyElement* element, uint64_t record) {
        m_element = element;
        m_record = record;
    }

    double read(PlyType type) {
        if (m_format == PlyFormat::Ascii) {
            std::string_view token;
            if (!m_text.nextToken(token))
                failTruncated();
            return m_text.parseDouble(token);
        }
        const size_t size = sizeOf(type);
        if (m_data.size() - m_pos < size)
            failTruncated();
        unsigned char bytes[8];
        std::memcpy(bytes, m_data.data() + m_pos, size);
        m_pos += size;
        const bool bigEndian = m_format == PlyFormat::BinaryBigEndian;
        if (bigEndian != (std::endian::native == std::endian::big))
            for (size_t i = 0; i < size / 2; ++i)
                std::swap(bytes[i], bytes[size - 1 - i]);
        return decode(type, bytes);
    }

    /// An integer value (a list count or a vertex index) in [0, limit).
    uint64_t readIndex(PlyType type, uint64_t limit, const char* what) {
        const double v = read(type);
        if (!(v >= 0.0) || v != std::floor(v) || v >= static_cast<double>(limit))
            fail(fmt::format("{} {} is out of range ({} allowed)", what, v, limit));
        return static_cast<uint64_t>(v);
    }

    /// Bytes left (binary) or characters left (ASCII).
    size_t remaining() const {
        return m_format == PlyFormat::Ascii ? m_text.rest().size() : m_data.size() - m_pos;
    }

    [[noreturn]] void fail(const std::string& message) const {
        const std::string where =
            m_element ? fmt::format("element '{}' {}: ", printableText(m_element->name), m_record)
                      : "";
        const std::string text = printableText(where + message, where.size() + message.size());
        if (m_format == PlyFormat::Ascii)
            throw Error(m_text.loc(), text);
        throw Error(FileLoc{m_path}, text);
    }

  private:
    [[noreturn]] void failTruncated() const {
        fail(fmt::format("unexpected end of file: the data is truncated ({} of {} records read)",
                         m_record, m_element ? m_element->count : 0));
    }

    static double decode(PlyType type, const unsigned char* b) {
        switch (type) {
            case PlyType::Int8:
                return static_cast<int8_t>(b[0]);
            case PlyType::UInt8:
                return b[0];
            case PlyType::Int16:
                return load<int16_t>(b);
            case PlyType::UInt16:
                return load<uint16_t>(b);
            case PlyType::Int32:
                return load<int32_t>(b);
            case PlyType::UInt32:
                return load<uint32_t>(b);
            case PlyType::Float32:
                return load<float>(b);
            case PlyType::Float64:
                return load<double>(b);
        }
        return 0.0;
    }
    template <typename T>
    static double load(const unsigned char* b) {
        T v;
        std::memcpy(&v, b, sizeof(T));
        return static_cast<double>(v);
    }

    std::string m_path;
    std::string_view m_data;
    size_t m_pos = 0;
    PlyFormat m_format;
    TextReader m_text;
    const PlyElement* m_element = nullptr;
    uint64_t m_record = 0;
};

// The fewest bytes one record of `e` can take: a claimed count is checked against what is
// left of the file before anything is allocated.
size_t minRecordBytes(const PlyElement& e, PlyFormat format) {
    size_t bytes = 0;
    for (const PlyProperty& p : e.properties)
        bytes += format == PlyFormat::Ascii ? 2 : sizeOf(p.isList ? p.countType : p.type);
    return bytes;
}

enum class Role { Other, X, Y, Z, NX, NY, NZ, U, V };

class PlyLoader {
  public:
    PlyLoader(const std::filesystem::path& path, const std::string& text)
        : m_path(path), m_text(text) {}
    Scene load();

  private:
    void readVertices(PlyDataReader& data, const PlyElement& e);
    void readFaces(PlyDataReader& data, const PlyElement& e, uint64_t vertexCount);
    void skip(PlyDataReader& data, const PlyElement& e);

    std::filesystem::path m_path;
    const std::string& m_text;
    Mesh m_mesh;
    uint64_t m_skippedPolygons = 0;
};

void PlyLoader::skip(PlyDataReader& data, const PlyElement& e) {
    for (uint64_t r = 0; r < e.count; ++r) {
        data.setContext(&e, r);
        for (const PlyProperty& p : e.properties) {
            if (!p.isList) {
                data.read(p.type);
                continue;
            }
            const uint64_t n = data.readIndex(p.countType, data.remaining() + 1, "list length");
            for (uint64_t i = 0; i < n; ++i)
                data.read(p.type);
        }
    }
}

void PlyLoader::readVertices(PlyDataReader& data, const PlyElement& e) {
    std::vector<Role> roles;
    bool has[9] = {};
    for (const PlyProperty& p : e.properties) {
        Role r = Role::Other;
        const std::string& n = p.name;
        if (p.isList) {
            r = Role::Other;
        } else if (n == "x") {
            r = Role::X;
        } else if (n == "y") {
            r = Role::Y;
        } else if (n == "z") {
            r = Role::Z;
        } else if (n == "nx") {
            r = Role::NX;
        } else if (n == "ny") {
            r = Role::NY;
        } else if (n == "nz") {
            r = Role::NZ;
        } else if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") {
            r = Role::U;
        } else if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") {
            r = Role::V;
        }
        roles.push_back(r);
        has[static_cast<int>(r)] = true;
    }
    if (!has[static_cast<int>(Role::X)] || !has[static_cast<int>(Role::Y)] ||
        !has[static_cast<int>(Role::Z)])
        throw Error(FileLoc{m_path.string()}, "element 'vertex' lacks property x, y or z");
    const bool normals = has[static_cast<int>(Role::NX)] && has[static_cast<int>(Role::NY)] &&
                         has[static_cast<int>(Role::NZ)];
    const bool uvs = has[static_cast<int>(Role::U)] && has[static_cast<int>(Role::V)];
    const size_t count = static_cast<size_t>(e.count);
    m_mesh.positions.resize(count);
    if (normals)
        m_mesh.normals.resize(count);
    if (uvs)
        m_mesh.uvs.resize(count);
    for (size_t r = 0; r < count; ++r) {
        data.setContext(&e, r);
        double value[9] = {};
        for (size_t i = 0; i < e.properties.size(); ++i) {
            const PlyProperty& p = e.properties[i];
            if (p.isList) {
                const uint64_t n = data.readIndex(p.countType, data.remaining() + 1, "list length");
                for (uint64_t k = 0; k < n; ++k)
                    data.read(p.type);
                continue;
            }
            value[static_cast<int>(roles[i])] = data.read(p.type);
        }
        const glm::vec3 pos{toFloat(value[1]), toFloat(value[2]), toFloat(value[3])};
        if (!std::isfinite(pos.x) || !std::isfinite(pos.y) || !std::isfinite(pos.z))
            data.fail(fmt::format("non-finite vertex position ({}, {}, {})", pos.x, pos.y, pos.z));
        m_mesh.positions[r] = pos;
        if (normals)
            m_mesh.normals[r] = {toFloat(value[4]), toFloat(value[5]), toFloat(value[6])};
        if (uvs)
            m_mesh.uvs[r] = {toFloat(value[7]), 1.0f - toFloat(value[8])};
    }
}

void PlyLoader::readFaces(PlyDataReader& data, const PlyElement& e, uint64_t vertexCount) {
    std::vector<uint32_t> polygon;
    for (uint64_t r = 0; r < e.count; ++r) {
        data.setContext(&e, r);
        bool seenIndices = false;
        for (const PlyProperty& p : e.properties) {
            if (!p.isList) {
                data.read(p.type);
                continue;
            }
            const uint64_t n = data.readIndex(p.countType, data.remaining() + 1, "list length");
            const bool isIndices =
                !seenIndices && (p.name == "vertex_indices" || p.name == "vertex_index");
            if (!isIndices) {
                for (uint64_t k = 0; k < n; ++k)
                    data.read(p.type);
                continue;
            }
            seenIndices = true;
            polygon.clear();
            for (uint64_t k = 0; k < n; ++k)
                polygon.push_back(
                    static_cast<uint32_t>(data.readIndex(p.type, vertexCount, "vertex index")));
            if (polygon.size() < 3) {
                ++m_skippedPolygons;
                continue;
            }
            for (size_t k = 1; k + 1 < polygon.size(); ++k) {
                m_mesh.indices.push_back(polygon[0]);
                m_mesh.indices.push_back(polygon[k]);
                m_mesh.indices.push_back(polygon[k + 1]);
            }
        }
    }
}

Scene PlyLoader::load() {
    TextReader reader(m_path.string(), m_text);
    PlyHeader header = parseHeader(reader);
    const std::string_view rest = reader.rest();
    PlyDataReader data(m_path.string(), rest, header.format, header.dataLine);

    const PlyElement* vertex = nullptr;
    const PlyElement* face = nullptr;
    uint64_t minBytes = 0;
    for (const PlyElement& e : header.elements) {
        if (e.name == "vertex" && !vertex)
            vertex = &e;
        if (e.name == "face" && !face)
            face = &e;
        const size_t perRecord = minRecordBytes(e, header.format);
        // An ASCII file's last value needs no separator after it, hence the + 1.
        if (perRecord > 0 && e.count > (rest.size() + 1) / perRecord)
            throw Error(FileLoc{m_path.string()},
                        fmt::format("element '{}' claims {} records, more than the {} bytes of "
                                    "data left can hold (truncated or corrupt file)",
                                    printableText(e.name), e.count, rest.size()));
        minBytes += perRecord * e.count;
    }
    if (minBytes > rest.size() + 1)
        throw Error(FileLoc{m_path.string()},
                    fmt::format("the header describes at least {} bytes of data but only {} "
                                "follow (truncated file)",
                                minBytes, rest.size()));
    if (!vertex)
        throw Error(FileLoc{m_path.string()}, "no 'vertex' element");
    if (vertex->count > std::numeric_limits<uint32_t>::max())
        throw Error(FileLoc{m_path.string()},
                    fmt::format("{} vertices are more than 32-bit indices address", vertex->count));
    if (face) {
        const auto hasIndices = [](const PlyProperty& p) {
            return p.isList && (p.name == "vertex_indices" || p.name == "vertex_index");
        };
        if (std::none_of(face->properties.begin(), face->properties.end(), hasIndices))
            throw Error(FileLoc{m_path.string()},
                        "element 'face' has no list property 'vertex_indices'");
    }

    for (const PlyElement& e : header.elements) {
        if (e.properties.empty())
            continue;  // nothing to read, however many it claims
        if (&e == vertex) {
            readVertices(data, e);
        } else if (&e == face) {
            readFaces(data, e, vertex->count);
        } else {
            skip(data, e);
        }
    }
    if (m_skippedPolygons > 0)
        spdlog::warn("{}: skipped {} faces with fewer than 3 vertices", m_path.string(),
                     m_skippedPolygons);

    Scene scene;
    scene.name = m_path.stem().string();
    scene.source = m_path;
    m_mesh.name = scene.name;
    scene.meshes.push_back(std::move(m_mesh));
    scene.materials.push_back(makeDefaultMaterial());
    finishScene(scene);
    return scene;
}

}  // namespace

Scene loadPly(const std::filesystem::path& path) {
    const std::string text = readInputFile(path);
    return PlyLoader(path, text).load();
}

}  // namespace svogi
