// `candela render` with mesh files, inline meshes and image textures: a scene with a glTF, a PLY
// and a textured OBJ + MTL renders; every bad mesh or texture input exits 2 with one message
// naming the file, the key and the line, and writes nothing.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_harness.h"

using namespace candela::test;
using Catch::Contains;
using nlohmann::json;

namespace {

fs::path meshFixture(const std::string& name) {
    return fs::path(CANDELA_TEST_DATA_DIR) / "scene_io" / name;
}

// A tiny scene whose shapes are `shapes`, with the scene_io fixtures copied beside it.
void writeMeshScene(const TempDir& dir, const json& shapes,
                    const json& materials = json::object()) {
    json scene = {{"format", "candela/1"},
                  {"render", {{"spp", 2}, {"max_depth", 3}}},
                  {"camera",
                   {{"from", {0.5, 0.5, 3}},
                    {"to", {0.5, 0.5, 0}},
                    {"fov_deg", 50},
                    {"width", 8},
                    {"height", 8}}},
                  {"materials", materials},
                  {"shapes", shapes},
                  {"lights", json::array({{{"type", "dome"},
                                           {"spectrum", "D65"},
                                           {"radiance", {{"value", 100}, {"unit", "cd/m2"}}}}})},
                  {"outputs", {{"exr", "out.exr"}, {"png", "out.png"}}}};
    scene["materials"]["grey"] = {{"type", "diffuse"}, {"albedo", 0.5}};
    std::ofstream(dir.work / "scene.json") << scene.dump(1) << "\n";
    for (const char* f : {"quad.gltf", "quad.bin", "texels2x2.png", "materials.obj",
                          "materials.mtl", "square_binary.ply", "truncated_binary.ply",
                          "wrong_count.ply", "not_an_image.png", "no_uv_quad.obj"})
        fs::copy_file(meshFixture(f), dir.work / f);
}

void expectBad(const TempDir& dir, std::initializer_list<std::string> expected) {
    const std::set<std::string> before = listing(dir.work);
    const Run r = cli("render scene.json --quiet", dir);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(lineCount(r.err) == 1);
    for (const auto& s : expected) CHECK_THAT(r.err, Contains(s));
    CHECK(listing(dir.work) == before);
}

json mesh(const json& keys) {
    json m = {{"type", "mesh"}};
    m.update(keys);
    return m;
}

}  // namespace

TEST_CASE("render: glTF, PLY and a textured OBJ + MTL with its own materials", "[io]") {
    TempDir dir;
    writeMeshScene(
        dir, json::array({mesh({{"file", "quad.gltf"}}),
                          mesh({{"file", "square_binary.ply"}, {"material", "grey"}}),
                          mesh({{"file", "materials.obj"}, {"transform", {{"scale", 0.2}}}})}));
    const Run r = cli("render scene.json --quiet", dir);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 0);
    CHECK(fs::exists(dir.work / "out.exr"));
    CHECK(fs::exists(dir.work / "out.png"));
    CHECK_THAT(r.err, Contains("warning") && Contains("bump"));  // materials.mtl's map_bump
}

TEST_CASE("render bad mesh input: exit 2, file, key and line, nothing written", "[io]") {
    SECTION("missing mesh file") {
        TempDir dir;
        writeMeshScene(dir, json::array({mesh({{"file", "gone.ply"}, {"material", "grey"}})}));
        expectBad(dir, {"scene.json:", "shapes[0].file", "gone.ply", "no such mesh file"});
    }
    SECTION("truncated binary PLY") {
        TempDir dir;
        writeMeshScene(
            dir, json::array({mesh({{"file", "truncated_binary.ply"}, {"material", "grey"}})}));
        expectBad(dir, {"scene.json:", "shapes[0].file", "truncated_binary.ply"});
    }
    SECTION("PLY with a wrong element count") {
        TempDir dir;
        writeMeshScene(dir,
                       json::array({mesh({{"file", "wrong_count.ply"}, {"material", "grey"}})}));
        expectBad(dir, {"scene.json:", "shapes[0].file", "wrong_count.ply", "data lines"});
    }
    SECTION("unreadable texture") {
        TempDir dir;
        writeMeshScene(dir, json::array({mesh({{"file", "quad.gltf"}, {"material", "tex"}})}),
                       {{"tex",
                         {{"type", "diffuse"},
                          {"albedo", {{"texture", "not_an_image.png"}, {"encoding", "sRGB"}}}}}});
        expectBad(dir, {"scene.json:", "materials.tex.albedo.texture", "not_an_image.png"});
    }
    SECTION("texture on a mesh without UVs") {
        TempDir dir;
        writeMeshScene(dir, json::array({mesh({{"file", "no_uv_quad.obj"}, {"material", "tex"}})}),
                       {{"tex",
                         {{"type", "diffuse"},
                          {"albedo", {{"texture", "texels2x2.png"}, {"encoding", "sRGB"}}}}}});
        expectBad(dir, {"scene.json:", "shapes[0].material", "texture coordinates"});
    }
    SECTION("inline mesh with an index out of range") {
        TempDir dir;
        writeMeshScene(dir, json::array({mesh({{"positions", {0, 0, 0, 1, 0, 0, 0, 1, 0}},
                                               {"indices", {0, 1, 7}},
                                               {"material", "grey"}})}));
        expectBad(dir, {"scene.json:", "shapes[0].indices[2]", "out of range"});
    }
    SECTION("inline mesh with UVs of the wrong length") {
        TempDir dir;
        writeMeshScene(dir, json::array({mesh({{"positions", {0, 0, 0, 1, 0, 0, 0, 1, 0}},
                                               {"indices", {0, 1, 2}},
                                               {"uv", {0, 0, 1}},
                                               {"material", "grey"}})}));
        expectBad(dir, {"scene.json:", "shapes[0].uv", "multiple of 2"});
    }
}

TEST_CASE("OpenImageIO is loaded only for image files: scenes without them never need it", "[io]") {
    // picture_io/oiio_module.h: the module is dlopen'ed on the first image read. Pointed at a
    // file that does not exist, a scene without images still renders (PNG through libpng), and
    // one with a texture fails with one message naming the module, writing nothing.
    const std::string missing = "/nonexistent/libcandela_oiio.so";
    ::setenv("CANDELA_OIIO_MODULE", missing.c_str(), 1);
    {
        TempDir dir;
        writeMeshScene(dir,
                       json::array({mesh({{"file", "square_binary.ply"}, {"material", "grey"}})}));
        const Run r = cli("render scene.json --quiet", dir);
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 0);
        CHECK(fs::exists(dir.work / "out.png"));
    }
    {
        TempDir dir;
        writeMeshScene(dir, json::array({mesh({{"file", "quad.gltf"}, {"material", "tex"}})}),
                       {{"tex",
                         {{"type", "diffuse"},
                          {"albedo", {{"texture", "texels2x2.png"}, {"encoding", "sRGB"}}}}}});
        const std::set<std::string> before = listing(dir.work);
        const Run r = cli("render scene.json --quiet", dir);
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 1);  // not the scene's fault: an I/O error, not bad input (2)
        CHECK(lineCount(r.err) == 1);
        CHECK_THAT(r.err, Contains(missing) && Contains("OpenImageIO module"));
        CHECK(listing(dir.work) == before);
    }
    ::unsetenv("CANDELA_OIIO_MODULE");
}
