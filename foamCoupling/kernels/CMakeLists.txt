# bfbcouplingkernels: the pure-C11 numerical core of the OpenFOAM coupling
# library (drag, heat transfer, voidage, momentum exchange, particle location).
# The wmake-built libbfbCoupling links it from ${CMAKE_BINARY_DIR}/lib.
add_library(bfbcouplingkernels SHARED
  src/bfbCommon.c
  src/bfbDrag.c
  src/bfbHeatTransfer.c
  src/bfbVoidage.c
  src/bfbExchange.c
  src/bfbLocate.c
  src/bfbParticlesH5.c
  src/bfbParticlesXdmf.c
  src/bfbGasParticleHeat.c
  src/bfbWriteTimes.c)
target_include_directories(bfbcouplingkernels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Re_p, Ar and U_mf (bfbFluidization.h) are libbfbphysics's.
target_link_libraries(bfbcouplingkernels PUBLIC bfbphysics m)
# A write time is complete only with a whole DEM restart: LIGGGHTS's format check
# (liggghtsModels/kernels/restart) is linked in.
target_link_libraries(bfbcouplingkernels PRIVATE bfbliggghtskernels)
target_include_directories(bfbcouplingkernels PRIVATE ${PROJECT_SOURCE_DIR}/liggghtsModels/kernels/restart)
# particles.h5 (bfbParticlesH5.c): Debian's serial HDF5 ("hdf5" alone may be the
# Open MPI build), else whatever "hdf5" is.  PRIVATE: the public header does not
# include hdf5.h, and the shared library records libhdf5 as DT_NEEDED itself, so
# libbfbCoupling.so and the solver link with -lbfbcouplingkernels alone.
find_package(PkgConfig REQUIRED)
pkg_search_module(BFB_KERNELS_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial hdf5)
target_link_libraries(bfbcouplingkernels PRIVATE PkgConfig::BFB_KERNELS_HDF5)
set_target_properties(bfbcouplingkernels PROPERTIES
  C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Unit tests: one executable per header, a tiny assert helper, no framework.
# The time a case restarts from, for scripts (study driver, chained jobs)
add_executable(bfbLatestTime tools/bfbLatestTime.c)
target_link_libraries(bfbLatestTime PRIVATE bfbcouplingkernels)

# XDMF descriptions of a case's particles.h5 files, for ParaView
add_executable(bfbParticlesXdmf tools/bfbParticlesXdmf.c)
target_link_libraries(bfbParticlesXdmf PRIVATE bfbcouplingkernels)

foreach(t drag heat voidage exchange locate gasParticleHeat writeTimes particlesXdmf)
  add_executable(test_coupling_${t} tests/test_${t}.c)
  target_link_libraries(test_coupling_${t} PRIVATE bfbcouplingkernels)
  target_include_directories(test_coupling_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  bfb_add_test(NAME coupling_${t} LABEL unit COMMAND test_coupling_${t})
endforeach()

# particles.h5: the unit test reads the file back with the HDF5 C API itself.
add_executable(test_coupling_particlesH5 tests/test_particlesH5.c)
target_link_libraries(test_coupling_particlesH5 PRIVATE bfbcouplingkernels PkgConfig::BFB_KERNELS_HDF5)
target_include_directories(test_coupling_particlesH5 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
bfb_add_test(NAME coupling_particlesH5 LABEL unit COMMAND test_coupling_particlesH5)
# A CLI around the writer for tests of other tools (tests/foam/particlesH5Case.py).
# Linked with the kernels library only: proves that HDF5 comes with it.
add_executable(bfbWriteParticlesH5Test tests/write_particles_h5.c)
target_link_libraries(bfbWriteParticlesH5Test PRIVATE bfbcouplingkernels)
