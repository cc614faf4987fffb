// AtomicFile's temporaries: which stale ones a later run removes (its own file's, from a dead
// process of this host, nothing else), and the cleanup a signal handler runs before the process
// ends (picture_io/atomic_file.h).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "picture_io/atomic_file.h"
#include "support/scratch_dir.h"

namespace fs = std::filesystem;
using namespace candela;

namespace {

// The id of a process that has ended (a child reaped at once).
long deadPid() {
    const pid_t child = fork();
    if (child == 0) _exit(0);
    int status = 0;
    waitpid(child, &status, 0);
    return child;
}

void touch(const fs::path& p) { std::ofstream(p) << "data"; }

}  // namespace

TEST_CASE("stale temporaries: only the target's, of a dead process of this host, are removed",
          "[io]") {
    const fs::path dir = test::processScratchDir("candela-test-atomic") / "stale";
    fs::create_directories(dir);
    const std::string dead = std::to_string(deadPid()), host = temporaryHostTag();
    const fs::path stale = dir / (".x.exr." + host + "." + dead + ".0.tmp");
    // Kept: another host's (a folder shared by a cluster), this process's own, another file's,
    // a user's files that merely look like temporaries, one whose number would overflow a long.
    const fs::path kept[] = {
        dir / (".x.exr.otherhost." + dead + ".0.tmp"),
        dir / (".x.exr." + host + "." + std::to_string(::getpid()) + ".7.tmp"),
        dir / (".y.exr." + host + "." + dead + ".0.tmp"),
        dir / ".important.99999.0.tmp",
        dir / ".x.exr.99999.0.tmp",
        dir / (".x.exr." + host + ".123456789012345678901234.0.tmp"),
    };
    touch(stale);
    for (const fs::path& p : kept) touch(p);
    CHECK(removeStaleTemporaries(dir, "x.exr") == 1);
    CHECK_FALSE(fs::exists(stale));
    for (const fs::path& p : kept) {
        INFO(p);
        CHECK(fs::exists(p));
    }
    // An AtomicFile for the target clears the target's stale temporaries itself.
    const fs::path again = dir / (".z.png." + host + "." + dead + ".3.tmp");
    touch(again);
    {
        AtomicFile file(dir / "z.png");
        CHECK(file.tempPath().filename().string().find("." + host + ".") != std::string::npos);
    }
    CHECK_FALSE(fs::exists(again));
}

TEST_CASE("the host tag is short and file-name safe, so long output names keep their bytes",
          "[io]") {
    const std::string& tag = temporaryHostTag();
    CHECK_FALSE(tag.empty());
    CHECK(tag.size() <= 16);
    for (char c : tag) CHECK((std::isalnum(static_cast<unsigned char>(c)) || c == '-'));
    // The bound covers the name an AtomicFile really makes, and leaves a 255-byte file system
    // room for names of 200 bytes.
    const fs::path dir = test::processScratchDir("candela-test-atomic") / "tag";
    fs::create_directories(dir);
    AtomicFile file(dir / "x.exr");
    CHECK(file.tempPath().filename().string().size() <= longestTemporaryName("x.exr"));
    CHECK(file.tempPath().filename().string().find(tag) != std::string::npos);
    CHECK(longestTemporaryName(std::string(200, 'a')) <= 255);
}

TEST_CASE("a signal's cleanup unlinks the temporaries being written, never a finished file",
          "[io]") {
    const fs::path dir = test::processScratchDir("candela-test-atomic") / "signal";
    fs::create_directories(dir);
    AtomicFile finished(dir / "done.exr");
    touch(finished.tempPath());
    finished.commit();
    AtomicFile writing(dir / "big.exr");
    touch(writing.tempPath());
    REQUIRE(fs::exists(writing.tempPath()));
    removeLiveTemporariesForSignal();
    CHECK_FALSE(fs::exists(writing.tempPath()));
    CHECK(fs::exists(dir / "done.exr"));
}
