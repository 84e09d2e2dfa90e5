# The cluster module: in one process (glint_cluster_tests), and under mpirun
# with 2 and 3 ranks (label mpi): the module's own check and the command
# line's zoom sequences, posters, terrain tiles and planet tiles against one
# process, byte for byte, and a killed run resumed.
find_package(MPI REQUIRED COMPONENTS CXX)
glint_test(cluster)

add_executable(cluster_mpi_check mpi/cluster_mpi_check.cpp)
target_link_libraries(cluster_mpi_check PRIVATE glint::cluster MPI::MPI_CXX)
glint_driver_defaults(cluster_mpi_check)

# Open MPI in a container without a network or ssh: shared memory between the
# ranks of this machine (vader without its kernel-assisted copy, which needs
# ptrace rights), no remote launcher, root allowed, more ranks than cores.
set(GLINT_MPIRUN ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
# Under the sanitizers, Open MPI's components (loaded and unloaded at run
# time, so their frames cannot be named in tests/lsan.supp) leak by design:
# leak checks are off for processes started by mpirun; the same glint code
# in one process is leak-checked by the other tests and by cluster_cli_test.sh.
# HWLOC_COMPONENTS=-gl: hwloc's GL plugin opens every X display it can find (:0, :1, ...), so an
# Xvfb of a GL test running beside these would kill the ranks when it exits (XIO error 11).
set(GLINT_MPI_ENV HWLOC_COMPONENTS=-gl OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
    OMPI_MCA_plm_rsh_agent=false OMPI_MCA_rmaps_base_oversubscribe=1
    ASAN_OPTIONS=detect_leaks=0:abort_on_error=1)
foreach(ranks 2 3)
  add_test(NAME cluster_mpi_check_${ranks} COMMAND ${GLINT_MPIRUN} -n ${ranks} $<TARGET_FILE:cluster_mpi_check>)
  set_tests_properties(cluster_mpi_check_${ranks} PROPERTIES LABELS mpi TIMEOUT 300 ENVIRONMENT "${GLINT_MPI_ENV}")
endforeach()
add_test(NAME cluster_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_cli_test.sh $<TARGET_FILE:glint_cli>
         ${CMAKE_BINARY_DIR}/test-output/cluster_cli "${MPIEXEC_EXECUTABLE}")
set_tests_properties(cluster_cli PROPERTIES LABELS mpi TIMEOUT 900 ENVIRONMENT "${GLINT_MPI_ENV}")
add_test(NAME cluster_terrain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_terrain_test.sh $<TARGET_FILE:glint_cli>
         ${CMAKE_BINARY_DIR}/test-output/cluster_terrain "${MPIEXEC_EXECUTABLE}")
set_tests_properties(cluster_terrain PROPERTIES LABELS mpi TIMEOUT 300 ENVIRONMENT "${GLINT_MPI_ENV}")
add_test(NAME cluster_planet COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_planet_test.sh $<TARGET_FILE:glint_cli>
         ${CMAKE_BINARY_DIR}/test-output/cluster_planet "${MPIEXEC_EXECUTABLE}")
set_tests_properties(cluster_planet PROPERTIES LABELS mpi TIMEOUT 600 ENVIRONMENT "${GLINT_MPI_ENV}")
