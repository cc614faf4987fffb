// `candela validate [--report DIR] [--quick] [--threads N]` (SPEC.md section 7): runs Candela's
// own validation cases (validation/cases.h, the list the test suite runs too), prints one line
// per case and a summary, and with --report writes DIR/report.json and DIR/report.html
// (validation/report.h). Exit 0 when every case passes, 1 when one fails, 2 when the report
// folder cannot be written (checked before any case runs; nothing is written then).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "picture_io/pipeline_report.h"
#include "validation/cases.h"
#include "validation/report.h"
#include "validation/run.h"

namespace candela {
namespace {

struct ValidateCommand {
    std::string report;
    bool quick = false;
    int threads = 0;
};

void printCase(const validation::CaseResult& c) {
    char line[512];
    if (!c.error.empty()) {
        std::snprintf(line, sizeof line, "FAIL  %-12s %s: error: %s\n", c.group.c_str(),
                      c.name.c_str(), c.error.c_str());
    } else {
        const auto& s = c.summary;
        std::snprintf(line, sizeof line, "%s  %-12s %s: %.7g vs %.7g %s (%+.3g %%)%s, %.2f s\n",
                      c.passed ? "pass" : "FAIL", c.group.c_str(), c.name.c_str(), s.c.measured,
                      s.c.expected, c.unit.c_str(), 100 * s.deviation_relative,
                      c.points.empty() ? "" : (", " + std::to_string(c.points.size()) + " points").c_str(),
                      c.seconds);
    }
    std::cout << line << std::flush;
}

}  // namespace

CommandRunner registerValidateCommand(CLI::App& app) {
    auto cmd = std::make_shared<ValidateCommand>();
    CLI::App* sub = app.add_subcommand(
        "validate",
        "Run Candela's validation cases (closed forms, CIE 171, material identities, CIE "
        "colorimetry) against their independent expected values");
    sub->add_option("--report", cmd->report, "Write DIR/report.json and DIR/report.html");
    sub->add_flag("--quick", cmd->quick, "Only the quick cases (under a minute on two cores)");
    sub->add_option("--threads", cmd->threads, "Worker threads (default 0: all cores, as render)")
        ->check(integerIn(0, kMaxThreads));
    return [cmd]() {
        const std::filesystem::path dir(cmd->report);
        bool created = false;
        if (!cmd->report.empty()) created = preparePipelineReportFolder(dir);  // InputError: 2
        validation::RunContext ctx;
        ctx.threads = cmd->threads;
        const validation::ValidationRun run =
            validation::runValidation(validation::allCases(), cmd->quick, ctx, printCase);
        if (!cmd->report.empty()) {
            try {
                validation::writeReport(run, dir);
            } catch (...) {
                std::error_code ec;
                if (created) std::filesystem::remove(dir, ec);  // only if still empty
                throw;
            }
        }
        std::printf("%s: %d of %zu cases pass%s in %.1f s\n", run.failed == 0 ? "PASS" : "FAIL",
                    run.passed, run.cases.size(), cmd->quick ? " (--quick)" : " (full run)",
                    run.seconds);
        return run.failed == 0 ? 0 : 1;
    };
}

}  // namespace candela
