// Scenes in Python: loaded or built, and their materials, lights and cameras read and edited in
// place (a Renderer shares its scene; after an edit, tell it what changed).
#include "core/scene/scene.hpp"
#include "core/error.hpp"
#include "core/io/mitsuba_export.hpp"
#include "core/io/scene_loader.hpp"
#include "core/output_files.hpp"
#include "core/scene/cornell_box.hpp"
#include "core/scene/scene_lighting.hpp"
#include "python/bindings.hpp"
#include "python/glm_casters.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>

namespace svogi::python {
namespace {

// The elements of a scene's vector as references that keep the scene alive.
template <typename T>
py::list referencesTo(std::vector<T>& items, py::handle owner) {
    py::list list;
    for (T& item : items)
        list.append(py::cast(&item, py::return_value_policy::reference_internal, owner));
    return list;
}

std::string kindOf(const Light& light) {
    return toString(light.type);
}

}  // namespace

void bindScene(py::module_& m) {
    py::class_<Material>(m, "Material", "A glTF metallic-roughness material (linear colours).")
        .def_readwrite("name", &Material::name)
        .def_readwrite("base_color", &Material::baseColorFactor, "linear RGBA")
        .def_readwrite("emissive_factor", &Material::emissiveFactor, "linear RGB")
        .def_readwrite("emissive_strength", &Material::emissiveStrength)
        .def_readwrite("roughness", &Material::roughness)
        .def_readwrite("metallic", &Material::metallic)
        .def_readwrite("double_sided", &Material::doubleSided)
        .def_property_readonly("emission", &Material::emission, "emitted radiance, linear RGB")
        .def_property_readonly("is_light_surface",
                               [](const Material& mat) { return mat.isLightSurface; })
        .def("__repr__", [](const Material& mat) {
            return fmt::format("<svogi.Material '{}' base_color=({:g}, {:g}, {:g})>", mat.name,
                               mat.baseColorFactor.r, mat.baseColorFactor.g, mat.baseColorFactor.b);
        });

    py::class_<Light>(m, "Light", "A KHR_lights_punctual light, in glTF's units.")
        .def_readwrite("name", &Light::name)
        .def_property_readonly("type", &kindOf, "'point', 'directional' or 'spot'")
        .def_readwrite("color", &Light::color, "linear RGB")
        .def_readwrite("intensity", &Light::intensity, "cd (point, spot) or W/m^2 (directional)")
        .def_readwrite("position", &Light::position)
        .def_readwrite("direction", &Light::direction, "unit; the way the light travels")
        .def_readwrite("radius", &Light::radius, "sphere radius, m (0: a point)")
        .def_readwrite("range", &Light::range, "m (0: unbounded)")
        .def("__repr__", [](const Light& l) {
            return fmt::format("<svogi.Light '{}' {}>", l.name, toString(l.type));
        });

    py::class_<Camera>(m, "Camera")
        .def_readwrite("name", &Camera::name)
        .def_readwrite("position", &Camera::position)
        .def_readwrite("target", &Camera::target)
        .def_readwrite("up", &Camera::up)
        .def_readwrite("yfov", &Camera::yfov, "vertical field of view, radians");

    py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene")
        .def_readonly("name", &Scene::name)
        .def_property_readonly("source", [](const Scene& s) { return s.source; })
        .def_property_readonly("triangle_count", &Scene::triangleCount)
        .def_property_readonly("vertex_count", &Scene::vertexCount)
        .def_property_readonly("bounds",
                               [](const Scene& s) {
                                   const Bounds3f b = s.bounds();
                                   return py::make_tuple(b.min, b.max);
                               })
        .def_property_readonly(
            "materials",
            [](py::object self) { return referencesTo(self.cast<Scene&>().materials, self); },
            "The materials, edited in place (then Renderer.materials_changed()).")
        .def_property_readonly(
            "lights",
            [](py::object self) { return referencesTo(self.cast<Scene&>().lights, self); },
            "The lights, edited in place (then Renderer.lights_changed()).")
        .def_property_readonly(
            "cameras",
            [](py::object self) { return referencesTo(self.cast<Scene&>().cameras, self); })
        .def("has_light_source", &hasLightSource)
        .def(
            "add_sun",
            [](Scene& s, float azimuth, float elevation, float irradiance) {
                s.lights.push_back(makeSun(azimuth, elevation, irradiance));
            },
            py::arg("azimuth"), py::arg("elevation"),
            py::arg("irradiance") = DefaultSun::kIrradiance,
            "A directional light from azimuth and elevation (degrees), as svogi render --sun.")
        .def(
            "add_point_light",
            [](Scene& s, const glm::vec3& position, float intensity, float radius) {
                s.lights.push_back(makePointLight(position, intensity, radius));
            },
            py::arg("position"), py::arg("intensity"), py::arg("radius") = 0.0f,
            "A point light (intensity in cd; radius in m for soft shadows), as --light.")
        .def("copy", [](const Scene& s) { return std::make_shared<Scene>(s); })
        .def("__repr__", [](const Scene& s) {
            return fmt::format("<svogi.Scene '{}': {} triangles, {} materials, {} lights>", s.name,
                               s.triangleCount(), s.materials.size(), s.lights.size());
        });

    m.def(
        "load_scene",
        [](const std::filesystem::path& path, bool defaultLight) {
            auto scene = std::make_shared<Scene>(loadScene(path));
            if (defaultLight && !hasLightSource(*scene))
                scene->lights.push_back(makeDefaultSun());
            return scene;
        },
        py::arg("path"), py::arg("default_light") = true,
        "A glTF, OBJ, PLY or OFF scene. Without a light or an emissive material it gets svogi "
        "render's default sun, unless default_light is False. Raises svogi.Error naming the "
        "file and the problem.");
    m.def(
        "cornell_box",
        [](bool blocks) {
            CornellBoxOptions options;
            options.blocks = blocks;
            return std::make_shared<Scene>(makeCornellBox(options));
        },
        py::arg("blocks") = true, "The built-in Cornell box (svogi render cornell).");
    m.def(
        "export_mitsuba",
        [](const std::shared_ptr<Scene>& scene, const std::filesystem::path& folder,
           std::pair<int, int> size, int camera) {
            SVOGI_CHECK(scene != nullptr, "export_mitsuba: no scene");
            // As svogi export --mitsuba: the folder may not hold or be one of the scene's
            // inputs, and the files are in place only when all of them were written.
            OutputPlan outputs;
            outputs.addInputs(*scene);
            outputs.addOutputFolder("folder", folder);
            outputs.check();
            OutputFiles files;
            files.createFolder(folder);
            const MitsubaExportResult r = writeMitsubaScene(
                *scene, folder, {.width = size.first, .height = size.second, .camera = camera},
                files);
            files.commit();
            py::dict out;
            out["scene_file"] = r.sceneFile;
            out["metadata_file"] = r.metadataFile;
            out["meshes"] = r.meshes;
            out["textures"] = r.textures;
            out["emitters"] = r.emitters;
            out["integrator"] = r.integrator;
            out["notes"] = r.notes;
            return out;
        },
        py::arg("scene"), py::arg("folder"), py::arg("size") = std::make_pair(512, 512),
        py::arg("camera") = 0,
        "The scene as a Mitsuba 3 scene for a path-traced reference, as svogi export --mitsuba "
        "writes it (scene.xml, meshes/, textures/, svogi_export.json); tools/reference.py "
        "renders it. Returns what was written and the notes on where the reference differs.");
}

}  // namespace svogi::python
