#include "tools/stability_suite.hpp"

#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"
#include "core/error_line.hpp"
#include "core/io/image.hpp"
#include "core/io/scene_loader.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/scene_lighting.hpp"
#include "gpu/frame/render_pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <utility>

namespace svogi::tools {

namespace {

// ---- Scenes, built in double and stored as the loaders store them (float, world space) ----

// Appends the 6 faces of the box [lo, hi] * scale + offset, each with its own 4 vertices (flat
// normals).
void addBox(Mesh& mesh, const glm::dvec3& lo, const glm::dvec3& hi, double scale, double offset) {
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& face : faces) {
        const auto base = static_cast<uint32_t>(mesh.positions.size());
        for (const int c : face) {
            const glm::dvec3 p((c & 4) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 1) ? hi.z : lo.z);
            mesh.positions.emplace_back(p * scale + offset);
        }
        for (const uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
            mesh.indices.push_back(base + i);
    }
}

void addTriangle(Mesh& mesh, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.emplace_back(a);
    mesh.positions.emplace_back(b);
    mesh.positions.emplace_back(c);
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
}

// A scene of the meshes `build` fills, white (0.8), under the default sun.
Scene sceneOf(const std::string& name, const std::function<void(Mesh&)>& build) {
    Scene scene;
    scene.name = name;
    Material white;
    white.name = "white";
    white.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    scene.materials.push_back(white);
    Mesh mesh;
    mesh.name = name;
    build(mesh);
    computeVertexNormals(mesh);
    scene.meshes.push_back(std::move(mesh));
    scene.lights.push_back(makeDefaultSun());
    return scene;
}

// A 2 m floor slab with a 0.4 x 0.5 x 0.4 m box on it, scaled and moved along every axis.
Scene room(const std::string& name, double scale = 1.0, double offset = 0.0) {
    return sceneOf(name, [&](Mesh& m) {
        addBox(m, {-1.0, -0.05, -1.0}, {1.0, 0.0, 1.0}, scale, offset);
        addBox(m, {-0.2, 0.0, -0.2}, {0.2, 0.5, 0.2}, scale, offset);
    });
}

Scene withCamera(Scene scene, const glm::vec3& eye, const glm::vec3& target) {
    Camera camera;
    camera.name = "stability";
    camera.position = eye;
    camera.target = target;
    camera.yfov = 1.0f;
    camera.znear = 1e-3f;
    scene.cameras.push_back(camera);
    return scene;
}

Scene withLights(Scene scene, std::vector<Light> lights) {
    scene.lights = std::move(lights);
    return scene;
}

Scene withEmissiveBox(Scene scene, float emission) {
    Material glow;
    glow.name = "glow";
    glow.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    glow.emissiveFactor = glm::vec3(1.0f);
    glow.emissiveStrength = emission;
    scene.materials.push_back(glow);
    Mesh lamp;
    lamp.name = "lamp";
    lamp.material = 1;
    addBox(lamp, {0.4, 0.0, 0.4}, {0.6, 0.2, 0.6}, 1.0, 0.0);
    computeVertexNormals(lamp);
    scene.meshes.push_back(std::move(lamp));
    return scene;
}

// ---- Cases ----

struct Case {
    std::string group;
    std::string name;
    std::function<Scene()> scene;
    std::function<void(RenderOptions&)> settings = [](RenderOptions&) {};
    std::vector<std::string> refusedWith;  ///< empty: the case renders
    std::string onlyVolume;                ///< empty: both
    std::string sameAs;                    ///< a case it must render as, within `bound`
    double bound = 0.0;                    ///< RMSE over the other case's mean
    std::string needsFile;
    bool mustBeBlack = false;  ///< no light may reach the camera

    Case(std::string g, std::string n, std::function<Scene()> s)
        : group(std::move(g)), name(std::move(n)), scene(std::move(s)) {}
    Case& with(std::function<void(RenderOptions&)> f) {
        settings = std::move(f);
        return *this;
    }
    Case& refused(std::vector<std::string> words) {
        refusedWith = std::move(words);
        return *this;
    }
    Case& only(std::string volume) {
        onlyVolume = std::move(volume);
        return *this;
    }
    Case& rendersAs(std::string other, double rmseBound) {
        sameAs = std::move(other);
        bound = rmseBound;
        return *this;
    }
    Case& black() {
        mustBeBlack = true;
        return *this;
    }
    Case& needs(std::string path) {
        needsFile = std::move(path);
        return *this;
    }
};

const char* const kRoomCase = "a 2 m room (the reference of the rows below)";

std::vector<Case> cases(const StabilityOptions& o) {
    std::vector<Case> list;
    const auto add = [&](std::string group, std::string name,
                         std::function<Scene()> scene) -> Case& {
        return list.emplace_back(std::move(group), std::move(name), std::move(scene));
    };
    const auto theRoom = [] { return room("room"); };

    // Geometry.
    add("geometry", kRoomCase, theRoom);
    add("geometry", "the room 1e-4 m across", [] {
        return room("tiny", 1e-4);
    }).rendersAs(kRoomCase, 5e-3);
    add("geometry", "the room 1 km from the origin", [] {
        return room("km", 1.0, 1e3);
    }).rendersAs(kRoomCase, 0.05);
    add("geometry", "the room 1e6 m from the origin (floats 6 cm apart)", [] {
        return room("far", 1.0, 1e6);
    }).refused({"float32 positions are 0.0625 m apart", "move the scene"});
    add("geometry", "a single triangle", [] {
        return sceneOf("triangle", [](Mesh& m) {
            addTriangle(m, {-1.0, 0.0, -1.0}, {1.0, 0.0, -1.0}, {0.0, 0.0, 1.0});
        });
    });
    add("geometry", "an empty scene", [] {
        return sceneOf("empty", [](Mesh&) {});
    }).refused({"no triangles"});
    add("geometry", "a NaN vertex", [] {
        return sceneOf("nan", [](Mesh& m) {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            addTriangle(m, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {nan, 1.0, 0.0});
        });
    }).refused({"non-finite position"});
    add("geometry", "needle triangles (1.8 m long, 1e-6 m wide) over the room", [] {
        Scene s = room("needles");
        Mesh& m = s.meshes[0];
        for (int k = 0; k < 16; ++k) {
            const double a = 0.19634954 * k, y = 0.55 + 0.01 * k;
            const glm::dvec3 d(0.9 * std::cos(a), 0.0, 0.9 * std::sin(a));
            addTriangle(m, glm::dvec3(0.0, y, 0.0) - d, glm::dvec3(0.0, y, 0.0) + d,
                        glm::dvec3(0.0, y + 1e-6, 1e-6));
        }
        computeVertexNormals(m);
        return s;
    });
    add("geometry", "10^6 triangles in one voxel (inside a 1e-4 m cube on the box)", [] {
        Scene s = room("million");
        Mesh& m = s.meshes[0];
        std::mt19937 rng(14);
        std::uniform_real_distribution<double> u(0.0, 1e-4);
        const glm::dvec3 corner(0.013, 0.5003, 0.017);
        for (int k = 0; k < 1000000; ++k)
            addTriangle(m, corner + glm::dvec3(u(rng), u(rng), u(rng)),
                        corner + glm::dvec3(u(rng), u(rng), u(rng)),
                        corner + glm::dvec3(u(rng), u(rng), u(rng)));
        computeVertexNormals(m);
        return s;
    });
    add("geometry", "an open mesh (the box without its top) on a floor plane", [] {
        return sceneOf("open", [](Mesh& m) {
            addTriangle(m, {-1.0, 0.0, -1.0}, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0});
            addTriangle(m, {-1.0, 0.0, -1.0}, {-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0});
            Mesh box;
            addBox(box, {-0.2, 0.0, -0.2}, {0.2, 0.5, 0.2}, 1.0, 0.0);
            for (size_t i = 0; i < box.indices.size(); i += 3) {
                if (i / 6 == 3)  // the +y face
                    continue;
                addTriangle(m, box.positions[box.indices[i]], box.positions[box.indices[i + 1]],
                            box.positions[box.indices[i + 2]]);
            }
        });
    });
    add("geometry", "a non-manifold edge (four quads share one edge)", [] {
        return sceneOf("book", [](Mesh& m) {
            addTriangle(m, {-1.0, 0.0, -1.0}, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0});
            addTriangle(m, {-1.0, 0.0, -1.0}, {-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0});
            for (int k = 0; k < 4; ++k) {
                const double a = 0.6 + 0.6 * k;
                const glm::dvec3 t(0.5 * std::cos(a), 0.5 * std::sin(a), 0.0);
                const glm::dvec3 lo(0.0, 0.05, -0.4), hi(0.0, 0.05, 0.4);
                addTriangle(m, lo, hi, hi + t);
                addTriangle(m, lo, hi + t, lo + t);
            }
        });
    });
    for (const char* mesh : {"cube-shuffled", "elephant-with-holes"}) {
        const std::string path =
            (std::filesystem::path(o.meshDir) / (std::string(mesh) + ".off")).string();
        add("geometry", fmt::format("CGAL's {}.off", mesh), [path] {
            Scene s = loadScene(path);
            s.lights.push_back(makeDefaultSun());
            return s;
        }).needs(path);
    }

    // Grid.
    // Every power of two up to the octree's limit; the dense volume past 512^3 needs more than
    // the default 4 GiB budget (1024^3: 28.8 GiB), which it says.
    for (int res = 4; res <= o.maxResolution; res *= 2) {
        const auto atRes = [res](RenderOptions& r) { r.resolution = res; };
        if (res <= 512) {
            add("grid", fmt::format("{}^3", res), theRoom).with(atRes);
        } else {
            add("grid", fmt::format("{}^3", res), theRoom).with(atRes).only("octree");
            add("grid", fmt::format("{}^3", res), theRoom)
                .with(atRes)
                .refused({"over the memory budget"})
                .only("dense");
        }
    }
    add("grid", "2^3 (no voxel inside the padding)", theRoom)
        .with([](RenderOptions& r) { r.resolution = 2; })
        .refused({"at least 4"});
    add("grid", "4096^3, past the octree's 11 bits per axis", theRoom)
        .with([](RenderOptions& r) { r.resolution = 4096; })
        .refused({"at most 2048"})
        .only("octree");
    add("grid", "2048^3, past the memory budget (4 GiB)", theRoom)
        .with([](RenderOptions& r) { r.resolution = 2048; })
        .refused({"over the memory budget"})
        .only("dense");
    add("grid", "64^3 in a 1 MiB memory budget", theRoom)
        .with([](RenderOptions& r) {
            r.resolution = 64;
            r.memoryBudgetBytes = 1u << 20;
        })
        .refused({"budget"});

    // Cones.
    const auto cone = [&](std::string name, std::function<void(RenderOptions&)> f) -> Case& {
        return add("cones", std::move(name), theRoom).with(std::move(f));
    };
    cone("aperture 0.01 degrees", [](RenderOptions& r) { r.cone.diffuseApertureDeg = 0.01f; });
    cone("aperture 179 degrees", [](RenderOptions& r) { r.cone.diffuseApertureDeg = 179.0f; });
    cone("aperture 180 degrees", [](RenderOptions& r) {
        r.cone.diffuseApertureDeg = 180.0f;
    }).refused({"aperture", "(0, 180)"});
    cone("step factor 0.01", [](RenderOptions& r) { r.cone.stepFactor = 0.01f; });
    cone("step factor 1", [](RenderOptions& r) { r.cone.stepFactor = 1.0f; });
    cone("step factor 100", [](RenderOptions& r) {
        r.cone.stepFactor = 100.0f;
    }).refused({"step factor", "[0.01, 1]"});
    cone("step factor 1e-30", [](RenderOptions& r) {
        r.cone.stepFactor = 1e-30f;  // "> 0" once let through a march that never ends
    }).refused({"step factor", "[0.01, 1]"});
    cone("cone offset 0", [](RenderOptions& r) {
        r.cone.coneOffsetVoxels = 0.0f;
        r.cone.shadowConeOffsetVoxels = 0.0f;
    });
    cone("cone offset 100 voxels", [](RenderOptions& r) {
        r.cone.coneOffsetVoxels = 100.0f;
        r.cone.shadowConeOffsetVoxels = 100.0f;
    });
    cone("shadow cones, offset 0", [](RenderOptions& r) {
        r.cone.directShadows = DirectShadows::Cones;
        r.cone.shadowConeOffsetVoxels = 0.0f;
    });

    // Lights and camera.
    const auto lit = [&](std::string name, std::function<std::vector<Light>()> lights) {
        add("lights and camera", std::move(name),
            [lights] { return withLights(room("room"), lights()); });
    };
    lit("a point light of radius 0", [] {
        return std::vector{makePointLight({0.6f, 1.0f, 0.6f}, 1.0f, 0.0f)};
    });
    lit("a sphere light of radius 0.3 m", [] {
        return std::vector{makePointLight({0.6f, 1.0f, 0.6f}, 1.0f, 0.3f)};
    });
    add("lights and camera", "a point light inside the closed box", [] {
        return withLights(room("room"), {makePointLight({0.0f, 0.25f, 0.0f}, 1.0f)});
    }).black();
    lit("a sun 0.5 degrees above the horizon",
        [] { return std::vector{makeSun(30.0f, 0.5f, 3.0f)}; });
    lit("a point light 80 m away, outside the grid", [] {
        return std::vector{makePointLight({50.0f, 50.0f, 40.0f}, 6400.0f)};
    });
    add("lights and camera", "the camera inside the box", [] {
        return withCamera(room("room"), {0.0f, 0.25f, 0.0f}, {1.0f, 0.25f, 0.0f});
    });
    add("lights and camera", "the camera 5 m away, outside the grid", [] {
        return withCamera(room("room"), {3.0f, 2.0f, 4.0f}, {0.0f, 0.2f, 0.0f});
    });

    // Emission.
    add("emission", "an emitter of 1e-4 W/(m^2 sr)",
        [] { return withEmissiveBox(room("room"), 1e-4f); });
    add("emission", "an emitter of 60,000 W/(m^2 sr)",
        [] { return withEmissiveBox(room("room"), 6e4f); });
    add("emission", "an emitter of 100,000 W/(m^2 sr), past fp16", [] {
        return withEmissiveBox(room("room"), 1e5f);
    }).refused({"65504"});
    return list;
}

// ---- Running ----

// An error as one cell of the table: its one line (errorLine), with the table's column rule
// '|' a space, at most `limit` characters.
std::string tableCell(const std::string& message, size_t limit = 160) {
    std::string text = errorLine(message);
    std::replace(text.begin(), text.end(), '|', ' ');
    if (text.size() > limit)
        text = text.substr(0, limit - 3) + "...";
    return text;
}

bool holdsAll(const std::string& text, const std::vector<std::string>& words) {
    for (const std::string& w : words)
        if (text.find(w) == std::string::npos)
            return false;
    return true;
}

std::string expectation(const Case& c) {
    if (!c.refusedWith.empty())
        return "refused";
    if (c.mustBeBlack)
        return "renders black (no light escapes)";
    if (!c.sameAs.empty())
        return fmt::format("renders as the 2 m room (RMSE <= {:g} of its mean)", c.bound);
    return "renders, finite";
}

}  // namespace

std::vector<StabilityRow> runStabilitySuite(
    const StabilityOptions& options, const std::function<void(const StabilityRow&)>& progress) {
    std::vector<StabilityRow> rows;
    std::map<std::pair<std::string, std::string>, Image> images;  // (case, volume)
    for (const Case& c : cases(options)) {
        for (const char* volume : {"octree", "dense"}) {
            if (!c.onlyVolume.empty() && c.onlyVolume != volume)
                continue;
            StabilityRow row{c.group, c.name, expectation(c), volume, "", false, false};
            if (!c.needsFile.empty() && !std::filesystem::exists(c.needsFile)) {
                row.skipped = true;
                row.passed = true;
                row.outcome = fmt::format("skipped: {} is missing", c.needsFile);
                rows.push_back(row);
                progress(row);
                continue;
            }
            try {
                RenderOptions r;
                r.volume = parseVolumeKind(volume);
                r.resolution = 32;
                r.width = r.height = options.imageSize;
                c.settings(r);
                r.validate();
                const Scene scene = c.scene();
                RenderPipeline pipeline(scene, r);
                pipeline.renderFrame();
                Image image = pipeline.readImage();
                const double mean = meanRgb(image).x;
                if (!image.isFinite()) {
                    row.outcome = "FAILED: NaN or infinite pixels";
                } else if (!c.refusedWith.empty()) {
                    row.outcome = fmt::format(
                        "FAILED: rendered (mean {:.4g}) where it must be refused", mean);
                } else if (!c.sameAs.empty()) {
                    const auto it = images.find({c.sameAs, volume});
                    if (it == images.end()) {
                        row.outcome = "FAILED: its reference case did not render";
                    } else {
                        const double e = rmse(image, it->second) / meanRgb(it->second).x;
                        row.passed = e <= c.bound;
                        row.outcome = fmt::format("{}RMSE {:.2g} of the room's mean, mean {:.4g}",
                                                  row.passed ? "" : "FAILED: ", e, mean);
                    }
                } else if (c.mustBeBlack) {
                    row.passed = meanRgb(image) == glm::dvec3(0.0);
                    row.outcome =
                        fmt::format("{}mean {:.4g}", row.passed ? "black, " : "FAILED: ", mean);
                } else {
                    row.passed = true;
                    row.outcome = fmt::format("finite, mean {:.4g}", mean);
                }
                images.emplace(std::pair{c.name, std::string(volume)}, std::move(image));
            } catch (const Error& e) {
                const std::string message = e.what();
                row.passed = !c.refusedWith.empty() && holdsAll(message, c.refusedWith);
                row.outcome = (row.passed ? "refused: " : "FAILED: error: ") + tableCell(message);
            }
            rows.push_back(row);
            progress(row);
        }
    }
    return rows;
}

std::string stabilityTable(const std::vector<StabilityRow>& rows) {
    std::string table = "| group | case | expected | octree | dense |\n|---|---|---|---|---|\n";
    for (size_t i = 0; i < rows.size();) {
        const StabilityRow& first = rows[i];
        std::string octree = "-", dense = "-";
        size_t j = i;
        for (; j < rows.size() && rows[j].name == first.name && rows[j].group == first.group; ++j)
            (rows[j].volume == "octree" ? octree : dense) = rows[j].outcome;
        table += fmt::format("| {} | {} | {} | {} | {} |\n", first.group, first.name,
                             first.expected, octree, dense);
        i = j;
    }
    return table;
}

}  // namespace svogi::tools
