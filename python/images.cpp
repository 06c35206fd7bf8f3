// Images as NumPy arrays, their files and the error metrics (core/io/image.hpp,
// core/compare/image_metrics.hpp).
#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/io/image_channels.hpp"
#include "python/bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <cstring>

namespace svogi::python {

py::array_t<float> toArray(const Image& image, int channels) {
    py::array_t<float> array({image.height(), image.width(), channels});
    float* out = array.mutable_data();
    const float* in = image.data();
    const std::size_t pixels = static_cast<std::size_t>(image.width()) * image.height();
    for (std::size_t i = 0; i < pixels; ++i)
        std::memcpy(out + i * channels, in + i * 4, sizeof(float) * channels);
    return array;
}

Image fromArray(const py::array_t<float, py::array::c_style | py::array::forcecast>& array,
                const char* what) {
    const py::ssize_t channels = array.ndim() == 3 ? array.shape(2) : 0;
    SVOGI_CHECK(channels == 3 || channels == 4,
                "{}: expected an H x W x 3 or H x W x 4 array of floats, got {} dimensions", what,
                array.ndim());
    Image image(static_cast<int>(array.shape(1)), static_cast<int>(array.shape(0)),
                glm::vec4(1.0f));
    const float* in = array.data();
    float* out = image.data();
    const std::size_t pixels = static_cast<std::size_t>(image.width()) * image.height();
    for (std::size_t i = 0; i < pixels; ++i)
        std::memcpy(out + i * 4, in + i * channels, sizeof(float) * channels);
    return image;
}

py::dict channelsToDict(const ImageChannels& image) {
    py::dict channels;
    const std::size_t n = image.names.size();
    for (std::size_t c = 0; c < n; ++c) {
        py::array_t<float> plane({image.height, image.width});
        float* out = plane.mutable_data();
        for (std::size_t p = 0; p < static_cast<std::size_t>(image.width) * image.height; ++p)
            out[p] = image.values[p * n + c];
        channels[py::str(image.names[c])] = plane;
    }
    return channels;
}

py::object toPython(const nlohmann::json& value) {
    return py::module_::import("json").attr("loads")(value.dump());
}

void bindImages(py::module_& m) {
    using Array = py::array_t<float, py::array::c_style | py::array::forcecast>;
    m.def(
        "read_image",
        [](const std::filesystem::path& path, bool alpha) {
            return toArray(readImage(path), alpha ? 4 : 3);
        },
        py::arg("path"), py::arg("alpha") = false,
        "An EXR or PNG as float32 H x W x 3 (x 4 with alpha), linear, top row first.");
    m.def(
        "read_channels",
        [](const std::filesystem::path& path) { return channelsToDict(readExrChannels(path)); },
        py::arg("path"), "Every channel of an EXR by name, as float32 H x W (an --aovs file).");
    m.def(
        "write_image",
        [](const std::filesystem::path& path, const Array& image) {
            writeImage(path, fromArray(image, "image"));
        },
        py::arg("path"), py::arg("image"),
        "Writes .exr (32-bit float RGBA, exact) or .png (8-bit sRGB) from H x W x 3 or 4 floats.");

    // The metrics of svogi's error tables, on two images of one size.
    const auto metric = [&m](const char* name, double (*f)(const Image&, const Image&),
                             const char* doc) {
        m.def(
            name,
            [f](const Array& test, const Array& reference) {
                const Image a = fromArray(test, "test"), b = fromArray(reference, "reference");
                SVOGI_CHECK(a.width() == b.width() && a.height() == b.height(),
                            "test is {}x{} and reference {}x{}: the metrics need one size",
                            a.width(), a.height(), b.width(), b.height());
                return f(a, b);
            },
            py::arg("test"), py::arg("reference"), doc);
    };
    metric("rmse", &rmse, "Root-mean-square difference over the RGB channels.");
    metric(
        "relative_mse", [](const Image& a, const Image& b) { return relativeMse(a, b); },
        "Mean of (a - b)^2 / (b^2 + 0.01) over the RGB channels.");
    metric(
        "psnr", [](const Image& a, const Image& b) { return psnr(a, b); },
        "Peak signal-to-noise ratio in dB for a peak of 1.");
    metric("relative_mean_abs_difference", &relativeMeanAbsoluteDifference,
           "Mean |a - b| over the mean |b|.");
    m.def(
        "mean_rgb",
        [](const Array& image) {
            const glm::dvec3 mean = meanRgb(fromArray(image, "image"));
            return py::make_tuple(mean.x, mean.y, mean.z);
        },
        py::arg("image"), "The mean of each of R, G and B.");
}

}  // namespace svogi::python
