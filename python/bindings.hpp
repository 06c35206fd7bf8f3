#pragma once
// The Python module `svogi` (docs/python.md): one bind function per part, each in its own file.
// Values cross as NumPy arrays (images H x W x 3 float32, top row first) and dicts (the report).

#include "core/io/image.hpp"
#include "core/io/image_channels.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <string_view>

namespace svogi {
class GpuContext;
}

namespace svogi::python {

namespace py = pybind11;

/// Scene, Material, Light, Camera; load_scene, cornell_box.
void bindScene(py::module_& m);
/// Renderer (RenderPipeline over either volume, with svogi render's settings) and the settings'
/// names.
void bindRenderer(py::module_& m);
/// read_image, write_image and the image metrics.
void bindImages(py::module_& m);
/// voxelize (the GPU voxelizer's voxels as arrays) and validate (svogi validate); only where
/// svogi_validation is built (CGAL and OpenVDB found).
void bindVoxels(py::module_& m);

/// The process's one headless GL context, made current: made at the first call, shared by every
/// Renderer and call that needs it, and given up at interpreter exit (renderer.cpp).
std::shared_ptr<GpuContext> sharedContext();

/// A setting's key as its keyword argument ('-' becomes '_': step-factor -> step_factor) and
/// back; the command line's flag and the keyword name the same setting.
std::string keywordOf(std::string_view settingKey);
std::string settingKeyOf(std::string_view keyword);

/// `image` as float32 H x W x channels (3: RGB, 4: RGBA), a copy.
py::array_t<float> toArray(const Image& image, int channels);
/// An H x W x 3 or H x W x 4 float array as an Image (alpha 1 when absent); svogi::Error otherwise.
Image fromArray(const py::array_t<float, py::array::c_style | py::array::forcecast>& array,
                const char* what);
/// Each channel as a float32 H x W array, by name, in the image's order.
py::dict channelsToDict(const ImageChannels& image);
/// A JSON value as the Python value json.loads would give.
py::object toPython(const nlohmann::json& value);

}  // namespace svogi::python
