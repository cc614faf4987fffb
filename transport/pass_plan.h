// Progressive passes (SPEC.md section 8): a render is cut into passes of at most 8 samples of
// the job with the most samples, and after pass k (1-based) of `passes` every job - the camera and each sensor point - has floor(spp_job * k / passes) of its
// samples. The plan depends only on the spps, never on time or threads, so a run stopped after a
// pass and resumed, or split over MPI ranks, adds exactly the same samples in the same order as
// one uninterrupted run.
#pragma once

#include <algorithm>
#include <cstdint>

namespace candela {

struct PassPlan {
    // A pass gives the largest job at most 8 samples: fine enough for --time-limit and signals
    // (a pass of a 1920x1080 camera is some 16 million samples), coarse enough that the per-pass
    // bookkeeping (a parallel loop, a clock read, one MPI reduction) costs next to nothing.
    static constexpr int kSamplesPerPass = 8;

    int passes = 1;

    // The plan for jobs whose largest spp is max_spp.
    static PassPlan forMaxSpp(int max_spp) {
        return PassPlan{std::max(1, (max_spp + kSamplesPerPass - 1) / kSamplesPerPass)};
    }

    // Samples a job of `spp` samples has after pass `pass` (0: none; passes: all of them).
    int samplesAfter(int spp, int pass) const {
        return static_cast<int>(static_cast<int64_t>(spp) * pass / passes);
    }
};

}  // namespace candela
