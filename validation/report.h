// The report of `candela validate --report DIR`: DIR/report.json (schema "candela-validate/1")
// and DIR/report.html (one self-contained page, no network and no external files: a summary
// line, one table per group with expected, measured, standard error, deviation in sigma and in %
// and the verdict; inline SVG plots of measured / expected with error bars per group and of the
// deviation of every sensor point of each grid case).
//
// JSON: schema, quick, threads, seconds, passed, failed, all_passed, cases [{group, name, source,
// tolerance, unit, passed, seconds, error?, summary {label, expected, measured, stderr, window,
// deviation_sigma, deviation_percent, passed}, points [same as summary]}].
#pragma once

#include <filesystem>
#include <string>

namespace candela::validation {

struct ValidationRun;

std::string reportJson(const ValidationRun& run);
std::string reportHtml(const ValidationRun& run);

// Both files written to temporaries first, then moved into place (picture_io/atomic_file.h); the folder
// must exist (prepare it with picture_io/pipeline_report.h's preparePipelineReportFolder).
void writeReport(const ValidationRun& run, const std::filesystem::path& dir);

}  // namespace candela::validation
