// The report of `candela pipeline-check --report DIR`: DIR/report.json (schema
// "candela-pipeline-check/1") and DIR/report.html (one self-contained page: verdict, target and
// how it was decoded, findings, the 24 patches as reference | pipeline swatch pairs in inline
// SVG, and a table of XYZ, L*a*b*, output values and Delta E00 per patch).
//
// JSON keys: schema, illuminant, white_balance, ocio_config, target {kind, colorspace | display,
// view, view_colorspace, view_transform, view_transform_description}, decoding {method
// ("candela-definition" | "config-inverse-round-trip"), encoding, definition, matched_name,
// bounded}, chart {source, observer}, illuminant_white_XYZ, lab_white_XYZ, tolerance_de00,
// counted, mean_de00, max_de00, max_patch {number, name}, passed, findings [text], patches
// [{number, name, reference_XYZ, pipeline_XYZ, reference_Lab, pipeline_Lab, output_values,
// de00, out_of_gamut, shift_from_d65_de00}]. XYZ are relative (perfect white Y = 1).
//
// Swatch colours are sRGB (IEC 61966-2-1) of the XYZ, clipped to [0, 1]: how the page's own
// display shows reference and pipeline side by side.
#pragma once

#include <filesystem>
#include <string>

namespace candela {

struct PipelineCheck;

// Creates DIR if needed and proves it writable; InputError naming DIR otherwise. Returns
// whether it created DIR (so a later failure can remove it again).
bool preparePipelineReportFolder(const std::filesystem::path& dir);

// Both files written to temporaries first, then moved into place (picture_io/atomic_file.h).
void writePipelineReport(const PipelineCheck& check, const std::filesystem::path& dir);

std::string pipelineReportJson(const PipelineCheck& check);
std::string pipelineReportHtml(const PipelineCheck& check);

}  // namespace candela
