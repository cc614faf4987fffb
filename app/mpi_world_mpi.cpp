// MpiWorld over Open MPI (mpi_world.h): the only file of Candela that calls MPI_ functions.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/mpi_world.h"

namespace candela {
namespace {

bool g_started = false, g_collective = false;
bool g_expect_agreement = false, g_agreed = false;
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

void MpiWorld::expectAgreement() { g_expect_agreement = true; }
bool MpiWorld::agreementPending() {
    return g_started && g_size > 1 && g_expect_agreement && !g_agreed;
}

namespace {

// The first "key=value" line in which two identities (agree's texts) differ, as "key (a vs b)".
std::string firstDifference(const std::string& a, const std::string& b) {
    auto lines = [](const std::string& t) {
        std::vector<std::string> out;
        size_t from = 0;
        for (size_t nl; (nl = t.find('\n', from)) != std::string::npos; from = nl + 1)
            out.push_back(t.substr(from, nl - from));
        if (from < t.size()) out.push_back(t.substr(from));
        return out;
    };
    const auto la = lines(a), lb = lines(b);
    for (size_t i = 0; i < std::max(la.size(), lb.size()); ++i) {
        const std::string x = i < la.size() ? la[i] : "", y = i < lb.size() ? lb[i] : "";
        if (x == y) continue;
        const size_t eq = x.find('='), eq_y = y.find('=');
        const std::string key = x.substr(0, eq), key_y = y.substr(0, eq_y);
        if (key == key_y && eq != std::string::npos)
            return key + " (" + x.substr(eq + 1) + " against " + y.substr(eq_y + 1) + ")";
        return "'" + x + "' against '" + y + "'";
    }
    return "nothing";
}

}  // namespace

MpiWorld::Verdict MpiWorld::agree(int code, const std::string& text) {
    if (!g_started || g_size == 1) return {code, 0, code != 0 ? text : std::string()};
    g_agreed = true;
    CommTimer timer;
    // Every rank's code and text to rank 0, which decides; its verdict to every rank.
    const int mine[2] = {code, static_cast<int>(text.size())};
    std::vector<int> heads(g_rank == 0 ? 2 * g_size : 0);
    check(MPI_Gather(mine, 2, MPI_INT, heads.data(), 2, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
    std::vector<int> counts, offsets;
    std::string all;
    if (g_rank == 0) {
        for (int r = 0; r < g_size; ++r) {
            offsets.push_back(static_cast<int>(all.size()));
            counts.push_back(heads[2 * r + 1]);
            all.resize(all.size() + static_cast<size_t>(heads[2 * r + 1]));
        }
    }
    check(MPI_Gatherv(text.data(), mine[1], MPI_CHAR, all.data(), counts.data(), offsets.data(),
                      MPI_CHAR, 0, MPI_COMM_WORLD),
          "MPI_Gatherv");
    Verdict v;
    if (g_rank == 0) {
        auto textOf = [&](int r) { return all.substr(offsets[r], counts[r]); };
        for (int r = 0; r < g_size && v.code == 0; ++r)
            if (heads[2 * r] != 0) v = {heads[2 * r], r, textOf(r)};
        for (int r = 1; r < g_size && v.code == 0; ++r)
            if (textOf(r) != textOf(0))
                v = {2, r,
                     "error: rank " + std::to_string(r) + " prepared another run than rank 0: " +
                         firstDifference(textOf(r), textOf(0)) +
                         " (every rank must read the same scene, files and options)",
                     true};
    }
    int head[4] = {v.code, v.rank, static_cast<int>(v.message.size()), v.differs ? 1 : 0};
    check(MPI_Bcast(head, 4, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    v.code = head[0], v.rank = head[1], v.differs = head[3] != 0;
    v.message.resize(static_cast<size_t>(head[2]));
    check(MPI_Bcast(v.message.data(), head[2], MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
    return v;
}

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
