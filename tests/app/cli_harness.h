// Running the built `candela` binary from tests: a scratch folder per test, the exit code, stdout
// and stderr of one command, and small helpers to inspect what it left behind.
#pragma once

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace candela::test {

namespace fs = std::filesystem;

struct Run {
    int exit_code;
    std::string out, err;
};

// A scratch folder per test case: `work/` is where scenes and outputs live (and the working
// directory of the command); stderr goes to `root/`, so it never shows up in listings of work/.
struct TempDir {
    fs::path root, work;
    explicit TempDir(const std::string& prefix = "candela-test") {
        root = fs::temp_directory_path() / (prefix + "-" + std::to_string(std::random_device{}()));
        work = root / "work";
        fs::create_directories(work);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

// (Built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + std::string + "'".)
inline std::string quote(const fs::path& p) {
    std::string s(1, '\'');
    s.append(p.string());
    s.push_back('\'');
    return s;
}

// Runs `candela ARGS` in dir.work with no standard input; `prefix` goes before the binary (a
// wrapper such as setpriv).
inline Run cli(const std::string& args, const TempDir& dir, const std::string& prefix = "") {
    const fs::path err = dir.root / "stderr.txt";
    const std::string command = "cd " + quote(dir.work) + " && " + prefix + quote(CANDELA_BINARY) +
                                " " + args + " 2>" + quote(err) + " </dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string out;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    const int status = pclose(pipe);
    std::ifstream in(err);
    std::stringstream e;
    e << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, e.str()};
}

inline size_t lineCount(const std::string& s) {
    size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

inline std::string lastLine(std::string s) {
    while (!s.empty() && s.back() == '\n') s.pop_back();
    const size_t nl = s.rfind('\n');
    return nl == std::string::npos ? s : s.substr(nl + 1);
}

// Every file under `folder`, relative to it, hidden temporaries included.
inline std::set<std::string> listing(const fs::path& folder) {
    std::set<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(folder))
        if (!e.is_directory()) files.insert(fs::relative(e.path(), folder).string());
    return files;
}

inline fs::path fixture(const std::string& name) {
    return fs::path(CANDELA_TEST_DATA_DIR) / "app" / name;
}

// The tiny.json fixture scene (a quad.obj mesh under a light, with a camera and sensors).
inline nlohmann::json tinyScene() {
    std::ifstream in(fixture("tiny.json"));
    return nlohmann::json::parse(in);
}

inline std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

// Writes `scene` as dir.work/name with the quad.obj fixture beside it (or in `obj_folder` below
// it), so that scenes built from tiny.json find their mesh.
inline fs::path writeScene(const TempDir& dir, const nlohmann::json& scene,
                           const std::string& name = "scene.json",
                           const std::string& obj_folder = "") {
    const fs::path path = dir.work / name;
    writeText(path, scene.dump(2) + "\n");
    const fs::path obj_dir = path.parent_path() / obj_folder;
    fs::create_directories(obj_dir);
    fs::copy_file(fixture("quad.obj"), obj_dir / "quad.obj", fs::copy_options::overwrite_existing);
    return path;
}

// `candela ARGS`, which must succeed and print JSON: the parsed standard output.
inline nlohmann::json runJson(const TempDir& dir, const std::string& args) {
    const Run r = cli(args, dir);
    INFO("candela " << args << "\nstderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out);
}

inline std::vector<double> numbers(const nlohmann::json& a) { return a.get<std::vector<double>>(); }

}  // namespace candela::test
