# liggghtsModels/: C kernels, LIGGGHTS styles over them, and the liggghtsBFB launcher,
# built against Debian's prebuilt LIGGGHTS 3.8 (libliggghts-dev).
find_package(MPI REQUIRED COMPONENTS C CXX)
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
find_library(LIGGGHTS_LIBRARY liggghts)
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
  message(FATAL_ERROR "LIGGGHTS 3.8 not found: install Debian's liggghts and libliggghts-dev "
                      "(./Allwmake does), or configure with -DBFB_BUILD_LIGGGHTS=OFF")
endif()

# C kernels: no LIGGGHTS dependency, unit-tested on their own.
# The LSD contact's parameters and phi of the exact steps come from libbfbphysics.
add_library(bfbliggghtskernels STATIC
  kernels/args/bfbFixArgs.c
  kernels/args/bfbExchangeArgs.c
  kernels/args/bfbContactLsdArgs.c
  kernels/args/bfbHeatGranArgs.c
  kernels/args/bfbNveSphereArgs.c
  kernels/contact/bfbLsdContacts.c
  kernels/exchange/bfbExchangeInputs.c
  kernels/exchange/bfbRelaxation.c
  kernels/heat/bfbHeat.c
  kernels/heat/bfbHeatPairs.c
  kernels/heat/bfbPairList.c
  kernels/integrate/bfbSphereIntegrate.c
  kernels/restart/bfbRestartFile.c)
target_include_directories(bfbliggghtskernels PUBLIC kernels/args kernels/contact kernels/exchange kernels/heat kernels/integrate kernels/restart)
# Also linked into the coupling kernels (shared): the restart check serves both sides.
set_target_properties(bfbliggghtskernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(bfbliggghtskernels PUBLIC bfbphysics m)

# The styles and their registration: one shared library, used by liggghtsBFB and by
# the coupled solver (which calls bfbRegisterStyles on its in-process instance).
add_library(bfbliggghts SHARED
  launcher/bfbRegisterStyles.cpp
  launcher/bfbMessages.cpp
  launcher/bfbRestartCommands.cpp
  styles/bfbStyleError.cpp
  styles/fix_contact_lsd.cpp
  styles/fix_bfb_exchange.cpp
  styles/fix_heat_gran_bfb.cpp
  styles/fix_nve_sphere_bfb.cpp
  styles/pair_gran_lsd.cpp
  styles/fix_contact_history_bfb.cpp)
target_include_directories(bfbliggghts PUBLIC launcher styles ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(bfbliggghts PUBLIC bfbliggghtskernels ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)
# LIGGGHTS's headers are old-style C++; keep our warnings for our code only.
target_compile_options(bfbliggghts PRIVATE -Wno-unused-parameter -Wno-deprecated-copy)

add_executable(liggghtsBFB launcher/liggghtsBFB.cpp)
target_link_libraries(liggghtsBFB PRIVATE bfbliggghts)

# benchmarks/liggghts_heat_cost: the pair sums alone, scalar against four at a time
add_executable(bfbHeatPairsBench ${PROJECT_SOURCE_DIR}/benchmarks/liggghts_heat_cost/pairs_kernel.c)
target_link_libraries(bfbHeatPairsBench PRIVATE bfbliggghtskernels)
# benchmarks/dem_contact: the contact kernel alone, scalar against four at a time
add_executable(bfbLsdContactsBench ${PROJECT_SOURCE_DIR}/benchmarks/dem_contact/contacts_kernel.c)
target_link_libraries(bfbLsdContactsBench PRIVATE bfbliggghtskernels)

add_subdirectory(tests)
