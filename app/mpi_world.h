// The one wrapper around MPI (SPEC.md section 8): every MPI_ call of Candela is in
// mpi_world_mpi.cpp; a build without MPI (CMake option CANDELA_WITH_MPI=OFF, or no Open MPI
// found) compiles mpi_world_single.cpp instead, where the world is one process.
//
// MPI is started only when the process was launched by mpirun (Open MPI sets
// OMPI_COMM_WORLD_SIZE): `build/candela render ...` on its own never touches MPI.
#pragma once

#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace candela {

class MpiWorld {
  public:
    // Starts MPI if launched by mpirun (MPI_Init_thread, funneled), else a world of one.
    static void start(int* argc, char*** argv);
    // Ends MPI (MPI_Finalize) if it was started; safe to call more than once.
    static void stop();
    // Ends every rank of the job with `code` (MPI_Abort); with one process, std::exit(code).
    [[noreturn]] static void abortAll(int code);

    static int rank();
    static int size();
    static bool isRoot() { return rank() == 0; }
    // True once collective work began: an error from then on must abort every rank, or the
    // others would wait for this one forever.
    static bool inCollectivePhase();

    // The ranks agree to start their work together, once, before any other collective call:
    // each says whether it is ready (code 0, `text` the identity of the run it prepared) or
    // failed (code 2 or 1, `text` its message). The verdict, the same on every rank: code 0 if
    // every rank is ready with rank 0's identity; else the failure of the lowest failed rank, or
    // code 2 for the lowest rank whose run differs, `rank` naming it and `message` saying it.
    // A rank that fails before its command reaches the agreement joins it from its error
    // handler (agreementPending), so the others never wait for it forever.
    struct Verdict {
        int code = 0, rank = 0;
        std::string message;   // the failed rank's own message ("error: ..."), or the difference
        bool differs = false;  // the ranks prepared different runs (none failed)
    };
    static Verdict agree(int code, const std::string& text);
    // Set before the command runs, by commands whose ranks work together (render, measure).
    static void expectAgreement();
    // True when this process expects the agreement and has not yet made it.
    static bool agreementPending();

    // The bitwise OR of every rank's flags, on every rank (MPI_Allreduce).
    static uint32_t orFlags(uint32_t flags);
    // Every rank's values summed element by element, on every rank (MPI_Allreduce).
    static std::vector<double> sumOverRanks(std::vector<double> values);
    // The root receives every rank's bytes in rank order (its own included, moved in); the
    // other ranks send theirs and get an empty list. Any size (sent in pieces of <= 1 GiB).
    static std::vector<std::vector<char>> gatherToRoot(std::vector<char> mine);

    // Seconds this rank spent in the calls above (communication and waiting for the others).
    static double communicationSeconds();
    // True when the binary was built with MPI.
    static bool builtWithMpi();
};

// Thrown by a ready rank whose agreement (MpiWorld::agree) found another rank failed or
// different: the command ends with the verdict's code, rank 0 printing its message once.
struct RanksDisagree : std::exception {
    explicit RanksDisagree(MpiWorld::Verdict v) : verdict(std::move(v)) {}
    const char* what() const noexcept override { return verdict.message.c_str(); }
    MpiWorld::Verdict verdict;
};

}  // namespace candela
