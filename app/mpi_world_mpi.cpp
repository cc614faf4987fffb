// MpiWorld over Open MPI (mpi_world.h): the only file of Candela that calls MPI_ functions.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

#include "app/mpi_world.h"

namespace candela {
namespace {

bool g_started = false, g_collective = false;
int g_rank = 0, g_size = 1;
double g_comm_seconds = 0;

// Adds the time of one communication call to g_comm_seconds.
class CommTimer {
  public:
    CommTimer() : start_(std::chrono::steady_clock::now()) { g_collective = true; }
    ~CommTimer() {
        g_comm_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

  private:
    std::chrono::steady_clock::time_point start_;
};

void check(int code, const char* what) {
    if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

constexpr size_t kPieceBytes = size_t(1) << 30;  // MPI counts are ints: send in pieces

}  // namespace

void MpiWorld::start(int* argc, char*** argv) {
    if (g_started || !std::getenv("OMPI_COMM_WORLD_SIZE")) return;
    int provided = 0;
    check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    g_started = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

void MpiWorld::stop() {
    if (!g_started) return;
    g_started = false;
    MPI_Finalize();
}

void MpiWorld::abortAll(int code) {
    if (g_started) MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

int MpiWorld::rank() { return g_rank; }
int MpiWorld::size() { return g_size; }
bool MpiWorld::inCollectivePhase() { return g_started && g_collective; }

uint32_t MpiWorld::orFlags(uint32_t flags) {
    if (!g_started) return flags;
    CommTimer timer;
    uint32_t all = 0;
    check(MPI_Allreduce(&flags, &all, 1, MPI_UINT32_T, MPI_BOR, MPI_COMM_WORLD), "MPI_Allreduce");
    return all;
}

std::vector<double> MpiWorld::sumOverRanks(std::vector<double> values) {
    if (!g_started || values.empty()) return values;
    CommTimer timer;
    std::vector<double> sums(values.size());
    check(MPI_Allreduce(values.data(), sums.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                        MPI_SUM, MPI_COMM_WORLD),
          "MPI_Allreduce");
    return sums;
}

std::vector<std::vector<char>> MpiWorld::gatherToRoot(std::vector<char> mine) {
    std::vector<std::vector<char>> all;
    if (!g_started) {
        all.push_back(std::move(mine));
        return all;
    }
    CommTimer timer;
    constexpr int kSizeTag = 1, kDataTag = 2;
    if (g_rank != 0) {
        const unsigned long long n = mine.size();
        check(MPI_Send(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, kSizeTag, MPI_COMM_WORLD), "MPI_Send");
        for (size_t off = 0; off < mine.size(); off += kPieceBytes) {
            const int piece = static_cast<int>(std::min(kPieceBytes, mine.size() - off));
            check(MPI_Send(mine.data() + off, piece, MPI_BYTE, 0, kDataTag, MPI_COMM_WORLD),
                  "MPI_Send");
        }
        return all;
    }
    all.resize(g_size);
    all[0] = std::move(mine);
    for (int r = 1; r < g_size; ++r) {
        unsigned long long n = 0;
        check(MPI_Recv(&n, 1, MPI_UNSIGNED_LONG_LONG, r, kSizeTag, MPI_COMM_WORLD,
                       MPI_STATUS_IGNORE),
              "MPI_Recv");
        all[r].resize(n);
        for (size_t off = 0; off < n; off += kPieceBytes) {
            const int piece = static_cast<int>(std::min<size_t>(kPieceBytes, n - off));
            check(MPI_Recv(all[r].data() + off, piece, MPI_BYTE, r, kDataTag, MPI_COMM_WORLD,
                           MPI_STATUS_IGNORE),
                  "MPI_Recv");
        }
    }
    return all;
}

double MpiWorld::communicationSeconds() { return g_comm_seconds; }
bool MpiWorld::builtWithMpi() { return true; }

}  // namespace candela
