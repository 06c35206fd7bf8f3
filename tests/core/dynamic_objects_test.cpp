// Dynamic objects (core/scene/dynamic_objects.hpp): marking meshes by name, paths parsed and
// sampled exactly at their points and linearly between them, and the box a path sweeps.
#include "core/scene/dynamic_objects.hpp"
#include "core/error.hpp"
#include "core/scene/cornell_box.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace svogi;

namespace {

std::string errorOf(const auto& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

}  // namespace

TEST(DynamicObjects, MarkingByNameMarksThatMeshAndAGltfMeshsPrimitives) {
    Scene scene = makeCornellBox();
    Mesh a = scene.meshes.back();
    a.name = "statue#0";
    Mesh b = a;
    b.name = "statue#1";
    Mesh c = a;
    c.name = "statues";  // a longer name with the same start is another mesh
    scene.meshes.insert(scene.meshes.end(), {a, b, c});
    const std::vector<std::string> names = {"short_block", "statue"};
    markDynamicMeshes(scene, names);
    std::vector<std::string> marked;
    for (const std::size_t i : dynamicMeshIndices(scene))
        marked.push_back(scene.meshes[i].name);
    EXPECT_EQ(marked, (std::vector<std::string>{"short_block", "statue#0", "statue#1"}));
    EXPECT_TRUE(hasDynamicMeshes(scene));
    std::size_t triangles = 0;
    for (const std::size_t i : dynamicMeshIndices(scene))
        triangles += scene.meshes[i].triangleCount();
    EXPECT_EQ(dynamicTriangleCount(scene), triangles);
    EXPECT_FALSE(hasDynamicMeshes(makeCornellBox()));
}

TEST(DynamicObjects, AnUnknownNameIsAClearErrorAndMarksNothing) {
    Scene scene = makeCornellBox();
    const std::vector<std::string> names = {"short_block", "teapot"};
    const std::string message = errorOf([&] { markDynamicMeshes(scene, names); });
    EXPECT_NE(message.find("dynamic teapot: scene"), std::string::npos) << message;
    EXPECT_NE(message.find("tall_block"), std::string::npos) << message;  // lists the meshes
    EXPECT_FALSE(hasDynamicMeshes(scene));
}

TEST(DynamicObjects, TranslateMovesEveryPositionAndKeepsTheNormals) {
    Scene scene = makeCornellBox();
    Mesh& mesh = scene.meshes.back();
    const Mesh before = mesh;
    translateMesh(mesh, {0.25f, -0.5f, 0.125f});
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        EXPECT_EQ(mesh.positions[v], before.positions[v] + glm::vec3(0.25f, -0.5f, 0.125f));
    EXPECT_EQ(mesh.normals, before.normals);
}

TEST(DynamicObjects, MotionRecordsTheBoxLeftAndEnteredAndEachOffset) {
    Scene scene = makeCornellBox();
    const std::size_t last = scene.meshes.size() - 1;
    scene.meshes[last].dynamic = true;
    const Bounds3f before = scene.meshes[last].bounds();
    DynamicMotion motion(scene.meshes.size());
    EXPECT_FALSE(motion.moved());
    motion.translate(scene, last, {0.5f, 0.0f, 0.0f});
    motion.translate(scene, last, {0.0f, 0.25f, 0.0f});
    EXPECT_TRUE(motion.moved());
    EXPECT_EQ(motion.offset(last), glm::vec3(0.5f, 0.25f, 0.0f));
    Bounds3f expected = before;
    Bounds3f after = before;
    after.min += glm::vec3(0.5f, 0.25f, 0.0f);
    after.max += glm::vec3(0.5f, 0.25f, 0.0f);
    expected.expand(after);
    EXPECT_EQ(motion.region().min, expected.min);
    EXPECT_EQ(motion.region().max, expected.max);
    motion.clear();
    EXPECT_FALSE(motion.moved());
    EXPECT_TRUE(motion.region().isEmpty());
    EXPECT_EQ(motion.offset(last), glm::vec3(0.5f, 0.25f, 0.0f));  // kept across voxelizations
    // A static mesh, a mesh that does not exist and a move that is not finite are errors.
    EXPECT_NE(errorOf([&] {
                  motion.translate(scene, 0, {1.0f, 0.0f, 0.0f});
              }).find("is static"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  motion.translate(scene, 99, {1.0f, 0.0f, 0.0f});
              }).find("99"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  motion.translate(scene, last, {NAN, 0.0f, 0.0f});
              }).find("not finite"),
              std::string::npos);

    // A move another owner made (the viewer's shared scene), recorded from the box the mesh
    // left: the same region and offset as the move made here.
    Scene shared = makeCornellBox();
    shared.meshes[last].dynamic = true;
    DynamicMotion recorded(shared.meshes.size());
    for (const glm::vec3 delta : {glm::vec3(0.5f, 0.0f, 0.0f), glm::vec3(0.0f, 0.25f, 0.0f)}) {
        const Bounds3f left = shared.meshes[last].bounds();
        translateMesh(shared.meshes[last], delta);
        recorded.record(shared, last, left, delta);
    }
    EXPECT_EQ(recorded.offset(last), glm::vec3(0.5f, 0.25f, 0.0f));
    EXPECT_EQ(recorded.region().min, expected.min);
    EXPECT_EQ(recorded.region().max, expected.max);
    EXPECT_NE(errorOf([&] {
                  recorded.record(shared, 0, shared.meshes[0].bounds(), glm::vec3(1.0f));
              }).find("is static"),
              std::string::npos);
}

TEST(DynamicObjects, APathPassesThroughItsPointsAndIsLinearBetweenThem) {
    const ObjectPath path = ObjectPath::parse("0,0,0;1,0,0;1,2,-4", "--path");
    ASSERT_EQ(path.points().size(), 3u);
    EXPECT_EQ(path.at(0.0), glm::vec3(0.0f));
    EXPECT_EQ(path.at(0.5), glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(path.at(1.0), glm::vec3(1.0f, 2.0f, -4.0f));
    EXPECT_EQ(path.at(0.25), glm::vec3(0.5f, 0.0f, 0.0f));
    EXPECT_EQ(path.at(0.75), glm::vec3(1.0f, 1.0f, -2.0f));
    EXPECT_EQ(path.at(-1.0), path.at(0.0));  // clamped
    EXPECT_EQ(path.at(7.0), path.at(1.0));
    // Frames: the first at the start, the last at the end, evenly between.
    EXPECT_EQ(path.atFrame(0, 5), path.at(0.0));
    EXPECT_EQ(path.atFrame(2, 5), path.at(0.5));
    EXPECT_EQ(path.atFrame(4, 5), path.at(1.0));
    EXPECT_EQ(ObjectPath::parse("1,2,3", "--path").at(0.3), glm::vec3(1.0f, 2.0f, 3.0f));
}

TEST(DynamicObjects, TheSweepHoldsTheBoxAtEverySampleOfThePath) {
    const ObjectPath path = ObjectPath::parse("0,0,0;1,0.5,0;-1,0,2", "--path");
    const Bounds3f box{{-0.1f, 0.0f, 0.0f}, {0.1f, 0.3f, 0.2f}};
    const Bounds3f sweep = path.sweep(box);
    for (int i = 0; i <= 100; ++i) {
        const glm::vec3 t = path.at(i / 100.0);
        EXPECT_TRUE(glm::all(glm::lessThanEqual(sweep.min, box.min + t)) &&
                    glm::all(glm::greaterThanEqual(sweep.max, box.max + t)))
            << "sample " << i;
    }
    EXPECT_EQ(sweep.min, glm::vec3(-1.1f, 0.0f, 0.0f));
    EXPECT_EQ(sweep.max, glm::vec3(1.1f, 0.8f, 2.2f));
    EXPECT_TRUE(path.sweep(Bounds3f{}).isEmpty());
}

TEST(DynamicObjects, MalformedPathsAreClearErrors) {
    for (const char* text :
         {"", "1,2", "1,2,3,4", "1,2,3;", "a,b,c", "1,2,nan", "1,2,inf", "1,,3"}) {
        const std::string message = errorOf([&] { (void)ObjectPath::parse(text, "--path"); });
        EXPECT_NE(message.find("--path"), std::string::npos) << "'" << text << "': " << message;
    }
}
