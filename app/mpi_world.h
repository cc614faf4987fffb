// The one wrapper around MPI (SPEC.md section 8): every MPI_ call of Candela is in
// mpi_world_mpi.cpp; a build without MPI (CMake option CANDELA_WITH_MPI=OFF, or no Open MPI
// found) compiles mpi_world_single.cpp instead, where the world is one process.
//
// MPI is started only when the process was launched by mpirun (Open MPI sets
// OMPI_COMM_WORLD_SIZE): `build/candela render ...` on its own never touches MPI.
#pragma once

#include <cstdint>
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

}  // namespace candela
