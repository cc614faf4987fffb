// Long renders that survive (SPEC.md section 8), end to end through the built binary:
// interrupted by SIGINT after a pass and resumed from its checkpoint, a render writes the same
// bytes (EXR and sensor JSON) as one uninterrupted run; SIGKILL at random moments leaves every
// output whole or absent; --time-limit stops in time with the spp reached in the header; mpirun
// with 2 and 3 ranks writes the same bytes as one process; and bad checkpoints and options are
// refused with exit 2, the checkpoint untouched.

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "app/checkpoint.h"
#include "cli_harness.h"
#include "picture_io/image_file.h"
#include "picture_io/spectral_exr.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;
using namespace candela;
using namespace candela::test;

namespace {

// tiny.json (tests/data/app) resized: a camera and both kinds of sensor.
void writeScene(const TempDir& dir, const std::string& name, int size, int spp, double bin_nm = 10) {
    std::ifstream in(fixture("tiny.json"));
    json scene = json::parse(in);
    scene["camera"]["width"] = size;
    scene["camera"]["height"] = size;
    scene["render"]["spp"] = spp;
    scene["outputs"]["spectral_bin_nm"] = bin_nm;
    std::ofstream(dir.work / name) << scene.dump(1);
    fs::copy_file(fixture("quad.obj"), dir.work / "quad.obj", fs::copy_options::overwrite_existing);
}

std::string bytesOf(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

// Starts `candela ARGS` in dir.work in the background (stdout, stderr to files in dir.root).
pid_t spawn(const std::string& args, const TempDir& dir) {
    const std::string command = "cd " + quote(dir.work) + " && exec " + quote(CANDELA_BINARY) +
                                " " + args + " >" + quote(dir.root / "bg.out") + " 2>" +
                                quote(dir.root / "bg.err") + " </dev/null";
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

// Exit code, or 128 + signal for a process killed by one.
int waitFor(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string exrAttribute(const fs::path& p, const std::string& name) {
    const SpectralImage image = readSpectralExr(p.string());
    const auto it = image.attributes().find(name);
    return it == image.attributes().end() ? "" : it->second;
}

// Waits (up to a minute) until `path` exists: a background run's first checkpoint.
bool waitForFile(const fs::path& path) {
    const auto start = std::chrono::steady_clock::now();
    while (!fs::exists(path) && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return fs::exists(path);
}

bool haveMpirun() { return std::system("command -v mpirun >/dev/null 2>&1") == 0; }

// mpirun as CI runs it: as root in a container, more ranks than cores.
std::string mpirun(int ranks) {
    return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " +
           std::to_string(ranks) + " ";
}

}  // namespace

TEST_CASE("SIGINT after a pass, then --resume, gives the bytes of an uninterrupted run",
          "[app][progressive]") {
    TempDir dir;
    writeScene(dir, "s.json", 64, 1024);
    // The uninterrupted run.
    const Run full = cli("render s.json -o full.exr --quiet --threads 2", dir);
    REQUIRE(full.exit_code == 0);
    fs::rename(dir.work / "tiny.sensors.json", dir.work / "full.sensors.json");

    // The same render, stopped by SIGINT once its first checkpoint exists.
    const pid_t pid = spawn(
        "render s.json -o part.exr --quiet --threads 2 --checkpoint ck.bin --checkpoint-every 0.01",
        dir);
    REQUIRE(waitForFile(dir.work / "ck.bin"));
    kill(pid, SIGINT);
    REQUIRE(waitFor(pid) == 130);
    // The partial outputs are whole and say what they hold.
    const int spp_reached = std::stoi(exrAttribute(dir.work / "part.exr", "spp"));
    CHECK(spp_reached > 0);
    CHECK(spp_reached < 1024);
    CHECK(exrAttribute(dir.work / "part.exr", "sppRequested") == "1024");
    CHECK(exrAttribute(dir.work / "part.exr", "stoppedEarly") == "SIGINT");
    {
        std::ifstream in(dir.work / "tiny.sensors.json");
        const json partial = json::parse(in);
        CHECK(partial["spp_requested"] == 1024);
        CHECK(partial["stopped_early"] == "SIGINT");
        CHECK(partial["spp"].get<int>() < 1024);
    }

    const Run resumed = cli("render s.json -o part.exr --quiet --threads 1 --resume ck.bin", dir);
    REQUIRE(resumed.exit_code == 0);
    CHECK(bytesOf(dir.work / "part.exr") == bytesOf(dir.work / "full.exr"));
    CHECK(bytesOf(dir.work / "tiny.sensors.json") == bytesOf(dir.work / "full.sensors.json"));
}

TEST_CASE("measure stopped by SIGTERM and resumed prints the uninterrupted document",
          "[app][progressive]") {
    TempDir dir;
    writeScene(dir, "s.json", 8, 200000);
    const Run full = cli("measure s.json --quiet --spp 20000", dir);
    REQUIRE(full.exit_code == 0);
    const pid_t pid = spawn(
        "measure s.json --quiet --spp 20000 --checkpoint ck.bin --checkpoint-every 0.01", dir);
    REQUIRE(waitForFile(dir.work / "ck.bin"));
    kill(pid, SIGTERM);
    REQUIRE(waitFor(pid) == 143);
    const json partial = json::parse(bytesOf(dir.root / "bg.out"));
    CHECK(partial["stopped_early"] == "SIGTERM");
    const Run resumed = cli("measure s.json --quiet --spp 20000 --resume ck.bin", dir);
    REQUIRE(resumed.exit_code == 0);
    CHECK(resumed.out == full.out);
}

TEST_CASE("SIGUSR1 stops a render after its pass as SIGINT does: exit 138, the outputs say so",
          "[app][progressive]") {
    // mpirun kills its ranks a second after Ctrl-C or SIGTERM, but forwards SIGUSR1 to each.
    TempDir dir;
    writeScene(dir, "s.json", 64, 1024);
    const pid_t pid = spawn(
        "render s.json -o part.exr --quiet --threads 1 --checkpoint ck.bin --checkpoint-every 0.01",
        dir);
    REQUIRE(waitForFile(dir.work / "ck.bin"));
    kill(pid, SIGUSR1);
    REQUIRE(waitFor(pid) == 128 + SIGUSR1);
    CHECK(exrAttribute(dir.work / "part.exr", "stoppedEarly") == "SIGUSR1");
    CHECK(std::stoi(exrAttribute(dir.work / "part.exr", "spp")) < 1024);
    std::ifstream in(dir.work / "tiny.sensors.json");
    CHECK(json::parse(in)["stopped_early"] == "SIGUSR1");
}

TEST_CASE("SIGKILL at random moments leaves every output whole or absent", "[app][progressive]") {
    TempDir dir;
    // 1 nm bins: the EXR (470 channels) takes a while to write, so kills land in writes too.
    writeScene(dir, "s.json", 64, 32, 1);  // 4 passes: checkpoints between them
    std::mt19937 rng(12345);
    const Run timing = cli("render s.json --quiet --checkpoint ck.bin --checkpoint-every 0.001", dir);
    REQUIRE(timing.exit_code == 0);
    for (const char* f : {"tiny.exr", "tiny.png", "tiny.sensors.json", "ck.bin"})
        fs::remove(dir.work / f);
    int killed_running = 0;
    for (int i = 0; i < 20; ++i) {
        const pid_t pid =
            spawn("render s.json --quiet --checkpoint ck.bin --checkpoint-every 0.001", dir);
        std::this_thread::sleep_for(std::chrono::milliseconds(
            std::uniform_int_distribution<int>(30, 900)(rng)));
        kill(pid, SIGKILL);
        killed_running += waitFor(pid) == 128 + SIGKILL;
        INFO("kill " << i);
        if (fs::exists(dir.work / "tiny.exr")) {
            const SpectralImage image = readSpectralExr((dir.work / "tiny.exr").string());
            CHECK(image.width() == 64);
            CHECK(image.binCount() == 470);
        }
        if (fs::exists(dir.work / "tiny.png")) CHECK(readImageFile((dir.work / "tiny.png").string()).width == 64);
        if (fs::exists(dir.work / "tiny.sensors.json"))
            CHECK(json::parse(bytesOf(dir.work / "tiny.sensors.json"))["sensors"].size() == 2);
        if (fs::exists(dir.work / "ck.bin")) CHECK_NOTHROW(readCheckpoint((dir.work / "ck.bin").string()));
    }
    CHECK(killed_running > 0);
    // The next run into the folder clears the temporaries the killed ones left.
    const Run last = cli("render s.json --quiet", dir);
    REQUIRE(last.exit_code == 0);
    for (const std::string& f : listing(dir.work)) CHECK(f.find(".tmp") == std::string::npos);
}

TEST_CASE("a time limit of 2 s ends a long render near the limit with the spp reached in the header",
          "[app][progressive]") {
    TempDir dir;
    writeScene(dir, "s.json", 32, 1000000);
    const auto start = std::chrono::steady_clock::now();
    const Run r = cli("render s.json -o t.exr --quiet --time-limit 2", dir);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(r.exit_code == 0);
    // Candela stops before the pass that would not fit: its own clock (from the process start)
    // says when. A pass here is 8 spp of 32x32 pixels, milliseconds.
    const std::string line = r.out.substr(r.out.find("stopped early"));
    const double stopped_at = std::stod(line.substr(line.find(", ") + 2));
    CHECK(stopped_at <= 2.0);
    CHECK(stopped_at > 1.0);
    // The wall time adds start-up and writing; on a loaded machine these take seconds, so this
    // only guards against a run that ignores the limit (the whole render takes minutes).
    CHECK(seconds < 2 + 20);
    const int spp = std::stoi(exrAttribute(dir.work / "t.exr", "spp"));
    CHECK(spp > 0);
    CHECK(spp < 1000000);
    CHECK(exrAttribute(dir.work / "t.exr", "sppRequested") == "1000000");
    CHECK(exrAttribute(dir.work / "t.exr", "stoppedEarly") == "time limit");
    CHECK_THAT(r.out, Contains("stopped early (time limit)"));
}

TEST_CASE("mpirun -np 2 and -np 3 write the bytes of one process, camera and sensors",
          "[app][progressive][mpi]") {
#ifndef CANDELA_HAS_MPI
    WARN("candela was built without MPI (CANDELA_WITH_MPI=OFF): nothing to compare");
    return;
#endif
    if (!haveMpirun()) FAIL("candela is built with MPI but mpirun is missing (openmpi-bin)");
    TempDir dir;
    writeScene(dir, "s.json", 40, 16);
    REQUIRE(cli("render s.json -o one.exr --quiet", dir).exit_code == 0);
    fs::rename(dir.work / "tiny.sensors.json", dir.work / "one.sensors.json");
    const Run measure_one = cli("measure s.json --quiet --spp 64", dir);
    REQUIRE(measure_one.exit_code == 0);
    for (int ranks : {2, 3}) {
        INFO(ranks << " ranks");
        const std::string exr = "mpi" + std::to_string(ranks) + ".exr";
        const std::string command = "cd " + quote(dir.work) + " && " + mpirun(ranks) +
                                    quote(CANDELA_BINARY) + " render s.json -o " + exr +
                                    " --quiet > /dev/null 2>&1";
        REQUIRE(std::system(command.c_str()) == 0);
        CHECK(bytesOf(dir.work / exr) == bytesOf(dir.work / "one.exr"));
        CHECK(bytesOf(dir.work / "tiny.sensors.json") == bytesOf(dir.work / "one.sensors.json"));
        const std::string measure = "cd " + quote(dir.work) + " && " + mpirun(ranks) +
                                    quote(CANDELA_BINARY) + " measure s.json --quiet --spp 64 > " +
                                    quote(dir.root / "m.out") + " 2>/dev/null";
        REQUIRE(std::system(measure.c_str()) == 0);
        CHECK(bytesOf(dir.root / "m.out") == measure_one.out);
    }
}

TEST_CASE("mpirun: a rank that fails or prepared another run ends the job with exit 2, at once",
          "[app][progressive][mpi]") {
    // A rank that failed before the ranks started together returned to MPI_Finalize while the
    // others waited for it forever, silently; a rank with another seed or scene was mixed in.
#ifndef CANDELA_HAS_MPI
    WARN("candela was built without MPI (CANDELA_WITH_MPI=OFF): nothing to check");
    return;
#endif
    if (!haveMpirun()) FAIL("candela is built with MPI but mpirun is missing (openmpi-bin)");
    TempDir dir;
    writeScene(dir, "s.json", 16, 8);
    // Rank 1 runs with R1_ARGS in place of the scene file's name and after the others.
    std::ofstream(dir.work / "rank1.sh")
        << "if [ \"$OMPI_COMM_WORLD_RANK\" = 1 ]; then s=\"$1\"; c=\"$2\"; shift 2;"
           " exec \"$0\" \"$s\" ${R1_SCENE:-$c} \"$@\" $R1_ARGS; fi; exec \"$0\" \"$@\"\n";
    auto run = [&](const std::string& env, const std::string& command) {
        // timeout: a hang (the defect) fails the test in 2 minutes instead of stopping CI.
        std::string launch = mpirun(2);
        launch.insert(launch.find("mpirun --"), "timeout 120 ");
        const std::string line = "cd " + quote(dir.work) + " && " + env + " " + launch +
                                 "-x R1_SCENE -x R1_ARGS sh -c '. ./rank1.sh' " +
                                 quote(CANDELA_BINARY) + " " + command + " 2>" +
                                 quote(dir.root / "mpi.err") + " >/dev/null";
        const int status = std::system(line.c_str());
        std::ifstream in(dir.root / "mpi.err");
        std::stringstream e;
        e << in.rdbuf();
        return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, e.str());
    };
    const std::pair<int, std::string> good =
        run("R1_SCENE= R1_ARGS=", "render s.json -o a.exr --quiet");
    INFO(good.second);
    REQUIRE(good.first == 0);
    fs::remove(dir.work / "a.exr");
    struct Case {
        std::string env, command, message;
    };
    const Case cases[] = {
        {"R1_SCENE=missing.json R1_ARGS=", "render s.json -o a.exr --quiet",
         "rank 1: error: missing.json: no such scene file"},
        {"R1_SCENE= R1_ARGS='--seed 5'", "render s.json -o a.exr --quiet",
         "rank 1 prepared another run than rank 0: seed (5 against 1)"},
        {"R1_SCENE= R1_ARGS='--spp 4'", "measure s.json --quiet",
         "rank 1 prepared another run than rank 0: "},
        {"R1_SCENE= R1_ARGS='--bogus'", "render s.json -o a.exr --quiet", "rank 1: "},
    };
    for (const Case& c : cases) {
        const auto [code, err] = run(c.env, c.command);
        INFO(c.env << " " << c.command << ": " << err);
        CHECK(code == 2);  // not 124: timeout's, a hang
        CHECK_THAT(err, Contains(c.message));
        CHECK(err.find("candela: ") == err.rfind("candela: "));  // one message, from rank 0
        CHECK_FALSE(fs::exists(dir.work / "a.exr"));
    }
}

TEST_CASE("bad checkpoints and progressive options: exit 2, named, checkpoint untouched",
          "[app][progressive][errors]") {
    TempDir dir;
    writeScene(dir, "s.json", 16, 64);
    // A checkpoint: a time limit this short stops after the first pass and writes one.
    const Run first = cli("render s.json --quiet --time-limit 0.001 --checkpoint ck.bin", dir);
    REQUIRE(first.exit_code == 0);
    REQUIRE(fs::exists(dir.work / "ck.bin"));
    const std::string original = bytesOf(dir.work / "ck.bin");
    for (const char* f : {"tiny.exr", "tiny.png", "tiny.sensors.json"}) fs::remove(dir.work / f);
    auto refused = [&](const std::string& args, const std::string& message) {
        INFO(args);
        const Run r = cli(args, dir);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(message));
        CHECK(lineCount(r.err) == 1);
        CHECK(bytesOf(dir.work / "ck.bin") == original);
        CHECK_FALSE(fs::exists(dir.work / "tiny.exr"));
    };

    // Truncated.
    std::ofstream(dir.work / "short.bin", std::ios::binary)
        << original.substr(0, original.size() - 100);
    refused("render s.json --quiet --resume short.bin", "short.bin: truncated or damaged");
    // One byte changed in the sums.
    std::string flipped = original;
    flipped[flipped.size() - 50] ^= 0x10;
    std::ofstream(dir.work / "flipped.bin", std::ios::binary) << flipped;
    refused("render s.json --quiet --resume flipped.bin", "flipped.bin: damaged");
    // Another format version (another version of Candela).
    std::string other_version = original;
    const std::string magic = "candela-checkpoint ";
    other_version[other_version.find(magic) + magic.size()] = '7';  // the version's one digit
    std::ofstream(dir.work / "v7.bin", std::ios::binary) << other_version;
    refused("render s.json --quiet --resume v7.bin", "format version 7");
    // Not a checkpoint.
    refused("render s.json --quiet --resume s.json", "s.json: not a Candela checkpoint");
    // Other options.
    refused("render s.json --quiet --resume ck.bin --spp 32",
            "spp 64 in the checkpoint, 32 in this run");
    refused("render s.json --quiet --resume ck.bin --seed 5",
            "seed 1 in the checkpoint, 5 in this run");
    refused("measure s.json --quiet --resume ck.bin", "camera 16x16 in the checkpoint, none");
    // Another scene (the same name, changed contents).
    {
        std::ifstream in(dir.work / "s.json");
        json scene = json::parse(in);
        scene["materials"]["grey"]["albedo"] = 0.4;
        std::ofstream(dir.work / "s.json") << scene.dump(1);
    }
    refused("render s.json --quiet --resume ck.bin", "the checkpoint is of another scene");
    writeScene(dir, "s.json", 16, 64);
    // The scene file unchanged, its mesh edited (resumed in silence, mixing two meshes' samples).
    std::ofstream(dir.work / "quad.obj", std::ios::app) << "# edited\n";
    refused("render s.json --quiet --resume ck.bin",
            "the files the scene reads (meshes, textures, IES or spectrum files) changed");
    writeScene(dir, "s.json", 16, 64);
    // Options out of range.
    refused("render s.json --quiet --time-limit 0", "--time-limit must be > 0");
    refused("render s.json --quiet --time-limit -3", "--time-limit must be > 0");
    refused("measure s.json --quiet --checkpoint c.bin --checkpoint-every 0",
            "--checkpoint-every must be > 0");
    refused("render s.json --quiet --checkpoint nowhere/ck.bin", "does not exist");
    refused("render s.json --quiet --checkpoint .", "is a folder");
    refused("render s.json --quiet --resume missing.bin", "missing.bin: no such checkpoint");
    refused("render s.json --quiet --resume .", ".: is a folder, not a checkpoint");
}
