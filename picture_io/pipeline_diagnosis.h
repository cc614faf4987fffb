// What the errors of a pipeline check look like, in words: which patches were left out, whether
// the neutral row (patches 19-24) keeps its luminances (a tone curve, a transfer function
// applied or missed, an exposure factor), whether it keeps its neutrality (a white-point error:
// a missing or wrong chromatic adaptation), and whether only the chromatic patches are wrong
// (primaries: a mislabelled colour space). Heuristics on the measured Delta E00, for the reader;
// the verdict is the tolerance alone.
//
// Neutral luminance ratios Y_pipeline / Y_reference that agree within 5 % are a constant factor
// (exposure). Otherwise the tone slope s = d ln Y_pipeline / d ln Y_reference between the
// lightest and the darkest counted neutral above 10 % luminance (patches 19-22 under most lights)
// tells a missed curve (s ~ 2.1 when linear values are decoded with the sRGB curve), a curve too
// many (s ~ 0.45 when sRGB-encoded values are taken for linear) and anything else, a tone curve.
#pragma once

#include <string>
#include <vector>

namespace candela {

struct PipelineCheck;

std::vector<std::string> diagnosePipeline(const PipelineCheck& check);

}  // namespace candela
