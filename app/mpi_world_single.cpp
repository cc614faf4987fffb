// MpiWorld for a build without MPI: one process, no communication (mpi_world.h).
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

#include "app/mpi_world.h"

namespace candela {

void MpiWorld::start(int*, char***) {
    if (std::getenv("OMPI_COMM_WORLD_SIZE"))
        std::cerr << "candela: built without MPI (CANDELA_WITH_MPI=OFF): every process started "
                     "by mpirun renders the whole job on its own\n";
}
void MpiWorld::stop() {}
void MpiWorld::abortAll(int code) { std::exit(code); }
int MpiWorld::rank() { return 0; }
int MpiWorld::size() { return 1; }
bool MpiWorld::inCollectivePhase() { return false; }
MpiWorld::Verdict MpiWorld::agree(int code, const std::string& text) {
    return {code, 0, code != 0 ? text : std::string()};
}
void MpiWorld::expectAgreement() {}
bool MpiWorld::agreementPending() { return false; }
uint32_t MpiWorld::orFlags(uint32_t flags) { return flags; }
std::vector<double> MpiWorld::sumOverRanks(std::vector<double> values) { return values; }
std::vector<std::vector<char>> MpiWorld::gatherToRoot(std::vector<char> mine) {
    std::vector<std::vector<char>> all;
    all.push_back(std::move(mine));
    return all;
}
double MpiWorld::communicationSeconds() { return 0; }
bool MpiWorld::builtWithMpi() { return false; }

}  // namespace candela
