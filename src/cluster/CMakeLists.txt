# Work shared over MPI ranks (Open MPI from Debian: libopenmpi-dev), started by mpirun.
find_package(MPI REQUIRED COMPONENTS CXX)
glint_module(cluster DEPS glint::core PRIVATE_DEPS MPI::MPI_CXX)
