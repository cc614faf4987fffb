// Progressive passes (SPEC.md section 8): a render is cut into `passes` passes, and after pass k
// (1-based) every job - the camera and each sensor point - has floor(spp_job * k / passes) of its
// samples. The plan depends only on the spps, never on time or threads, so a run stopped after a
// pass and resumed, or split over MPI ranks, adds exactly the same samples in the same order as
// one uninterrupted run.
#pragma once

#include <algorithm>
#include <cstdint>

namespace candela {

struct PassPlan {
    // At most 256 passes: fine enough for --time-limit and signals, few enough that the
    // per-pass bookkeeping (a parallel loop, a clock read) costs nothing.
    static constexpr int kMaxPasses = 256;

    int passes = 1;

    // The plan for jobs whose largest spp is max_spp.
    static PassPlan forMaxSpp(int max_spp) { return PassPlan{std::clamp(max_spp, 1, kMaxPasses)}; }

    // Samples a job of `spp` samples has after pass `pass` (0: none; passes: all of them).
    int samplesAfter(int spp, int pass) const {
        return static_cast<int>(static_cast<int64_t>(spp) * pass / passes);
    }
};

}  // namespace candela
