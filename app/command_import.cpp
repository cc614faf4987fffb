// `candela import SCENE.pbrt -o SCENE.json [--strict]`: converts a pbrt-v4 scene (SPEC.md
// section 9) to Candela's scene JSON (section 3). Mesh and texture files stay files, referred to
// relative to the output's folder. The converted scene is loaded once before anything is written,
// so every error (naming the pbrt file and line) comes first and no output is left behind.
// Unsupported statements and parameters are reported on stderr, once per kind; --strict makes
// them errors (exit 2).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/output_targets.h"
#include "picture_io/atomic_file.h"
#include "scene_io/pbrt_scene.h"
#include "scene_io/scene_loader.h"
#include "spectral/error.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

// JSON as dump(2) but with arrays of numbers and strings on one line (meshes stay readable).
void writePretty(std::ostream& out, const nlohmann::json& v, int indent) {
    const std::string pad(indent, ' '), inner(indent + 2, ' ');
    if (v.is_object() && !v.empty()) {
        out << "{\n";
        size_t i = 0;
        for (auto it = v.begin(); it != v.end(); ++it, ++i) {
            out << inner << nlohmann::json(it.key()).dump() << ": ";
            writePretty(out, *it, indent + 2);
            out << (i + 1 < v.size() ? ",\n" : "\n");
        }
        out << pad << "}";
    } else if (v.is_array() && !v.empty() &&
               std::any_of(v.begin(), v.end(),
                           [](const nlohmann::json& e) { return e.is_object() || e.is_array(); })) {
        out << "[\n";
        for (size_t i = 0; i < v.size(); ++i) {
            out << inner;
            writePretty(out, v[i], indent + 2);
            out << (i + 1 < v.size() ? ",\n" : "\n");
        }
        out << pad << "]";
    } else {
        out << v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
}

struct ImportCommand {
    std::string scene;
    std::string output;
    bool strict = false;
};

int runImport(const ImportCommand& cmd) {
    if (!isPbrtScenePath(cmd.scene))
        throw InputError(cmd.scene + ": import reads pbrt-v4 scene files (.pbrt)");
    // A scene file is read as pbrt-v4 text or JSON by its name, so the output must be named
    // .json; which also keeps it off the pbrt files, meshes and textures it refers to.
    checkOutputTargets({{cmd.output, "-o", ".json"}});
    const fs::path out_path(cmd.output);
    std::string out_dir = out_path.parent_path().string();
    if (out_dir.empty()) out_dir = ".";
    PbrtImportOptions options;
    options.strict = cmd.strict;
    options.paths_relative_to = out_dir;
    options.output_stem = out_path.stem().string();
    const PbrtImport imported = importPbrtFile(cmd.scene, options);
    for (const std::string& w : imported.warnings) std::cerr << "candela: warning: " << w << "\n";
    // Load it as written (paths relative to the output) before writing anything.
    LoadOptions load;
    load.strict = cmd.strict;
    loadSceneFromDocument(imported.document(), out_dir, load);
    AtomicFile file(out_path);
    {
        std::ofstream out(file.tempPath());
        writePretty(out, imported.scene, 0);
        out << "\n";
        if (!out) throw IoError(cmd.output + ": cannot write");
    }
    file.commit();
    return 0;
}

}  // namespace

CommandRunner registerImportCommand(CLI::App& app) {
    auto cmd = std::make_shared<ImportCommand>();
    auto* sub = app.add_subcommand(
        "import", "Convert a pbrt-v4 scene (.pbrt) to a Candela scene file (JSON)");
    sub->add_option("SCENE", cmd->scene, "pbrt-v4 scene file")->required();
    sub->add_option("-o,--output", cmd->output, "Candela scene JSON to write")->required();
    sub->add_flag("--strict", cmd->strict,
                  "Unsupported pbrt-v4 statements and parameters are errors (exit 2)");
    return [cmd] { return runImport(*cmd); };
}

}  // namespace candela
