// The `candela` command. Everything happens in runCandela (cli.h) so it can be tested in-process;
// MPI (app/mpi_world.h) starts here when mpirun launched the process.
#include "app/cli.h"
#include "app/mpi_world.h"

int main(int argc, char** argv) {
    candela::MpiWorld::start(&argc, &argv);
    const int code = candela::runCandela(argc, argv);
    candela::MpiWorld::stop();
    return code;
}
