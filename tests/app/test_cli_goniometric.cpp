// The goniometric example (data/scenes/goniometric) through the `candela` command: it measures,
// its pbrt-v4 twin imports, and a bad image exits 2 naming the scene file, line and key, with
// nothing written.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

using namespace candela::test;

namespace {

const fs::path kExample = fs::path(CANDELA_SOURCE_DIR) / "data" / "scenes" / "goniometric";

void writeBytes(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

}  // namespace

TEST_CASE("goniometric example: measure works, a bad image exits 2 naming file, line and key",
          "[cli]") {
    TempDir dir;
    fs::copy_file(kExample / "batwing.json", dir.work / "batwing.json");
    fs::copy_file(kExample / "batwing.pfm", dir.work / "batwing.pfm");
    const Run ok = cli("measure batwing.json", dir);
    INFO(ok.err);
    REQUIRE(ok.exit_code == 0);
    const auto sensors = nlohmann::json::parse(ok.out)["sensors"];
    // Straight below, 2.5 m: E = 3000 lm x 0.4 / (1.3 pi sr) / 2.5^2 = 47.01 lx by the formula in
    // make_batwing.py; the 64 x 64 image's interpolant gives 0.9% more (README).
    CHECK(sensors[0]["illuminance_lx"][0].get<double>() == Approx(47.01).epsilon(0.015));

    // A 2 x 1 float PFM: an equal-area image must be square.
    writeBytes(dir.work / "batwing.pfm", std::string("Pf\n2 1\n-1.0\n") + std::string(8, '\0'));
    const std::set<std::string> before = listing(dir.work);
    const Run bad = cli("measure batwing.json", dir);
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("batwing.json:14: lights[0].distribution.goniometric: ") !=
          std::string::npos);
    CHECK(bad.err.find("must be square") != std::string::npos);
    CHECK(listing(dir.work) == before);
    fs::remove(dir.work / "batwing.pfm");
    const Run missing = cli("render batwing.json", dir);
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.find("batwing.pfm") != std::string::npos);
}

TEST_CASE("goniometric example: the pbrt-v4 twin imports to a goniometric point light", "[cli]") {
    TempDir dir;
    fs::copy_file(kExample / "batwing.pbrt", dir.work / "batwing.pbrt");
    fs::copy_file(kExample / "batwing.pfm", dir.work / "batwing.pfm");
    const Run r = cli("import batwing.pbrt -o batwing_imported.json", dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    std::ifstream in(dir.work / "batwing_imported.json");
    const auto scene = nlohmann::json::parse(in);
    const auto& light = scene["lights"][0];
    CHECK(light["distribution"]["goniometric"] == "batwing.pfm");
    CHECK(light["distribution"]["interpolation"] == "nearest");
    // power 3000 lm: I0 = P_max 3000 / k_e, close to the formula's 3000 x 1.164 / (1.3 pi).
    CHECK(light["intensity"]["value"].get<double>() == Approx(855.1).epsilon(0.01));
}
