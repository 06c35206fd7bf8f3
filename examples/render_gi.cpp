// Loads a scene (glTF, OBJ, PLY or OFF), builds the sparse voxel octree, renders the full
// solution (direct light and one bounce of cone-traced indirect light) and writes it as an EXR,
// then prints what each stage cost. A scene without a light gets svogi render's default sun. Usage:
// render_gi SCENE OUT.exr [RESOLUTION [WxH]]
#include <svogi/core/error.hpp>
#include <svogi/core/io/image.hpp>
#include <svogi/core/io/scene_loader.hpp>
#include <svogi/core/scene/scene_lighting.hpp>
#include <svogi/gpu/frame/render_pipeline.hpp>
#include <svogi/gpu/platform/context.hpp>
#include <svogi/gpu/platform/shader_program.hpp>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s SCENE OUT.exr [RESOLUTION [WxH]]\n", argv[0]);
        return 2;
    }
    try {
        svogi::Scene scene = svogi::loadScene(argv[1]);
        if (!svogi::hasLightSource(scene))  // as svogi render does: the default sun
            scene.lights.push_back(svogi::makeDefaultSun());
        svogi::RenderOptions options;  // the octree, anisotropic, mode gi: svogi render's defaults
        options.resolution = argc > 3 ? std::stoi(argv[3]) : 64;
        if (argc > 4 && std::sscanf(argv[4], "%dx%d", &options.width, &options.height) != 2)
            throw svogi::Error(std::string("expected an image size WxH, got ") + argv[4]);
        options.validate();

        const auto context = svogi::createHeadlessContext();  // EGL: no window, no GPU needed
        svogi::RenderPipeline pipeline(scene, options);
        pipeline.renderFrame();
        svogi::writeImage(argv[2], pipeline.readImage());

        std::printf("shaders: %s\n", svogi::shaderDirectory().c_str());
        std::printf("%s", pipeline.timer().toTable().c_str());
        std::printf("wrote %s\n", argv[2]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "render_gi: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
