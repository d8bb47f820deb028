# bubbles/: bfbBubbles, the standalone bubble identifier (issue 7). C11, no OpenFOAM link.
find_package(PkgConfig REQUIRED)
# Debian's serial HDF5 (pkg-config "hdf5" may resolve to the OpenMPI build).
pkg_check_modules(BFB_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
find_package(ZLIB REQUIRED)

add_library(bfbbubbles_core STATIC
  src/foamio.c src/foamlist.c src/mesh.c src/label.c src/correlations.c src/particles.c src/h5out.c)
target_include_directories(bfbbubbles_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# libbfbphysics: the bed surface of Eq. (31), the one bedStatistics takes (one H_bed for
# one field), and the Wen-Yu U_mf.
target_link_libraries(bfbbubbles_core PUBLIC bfbphysics PkgConfig::BFB_HDF5 ZLIB::ZLIB m)
# Error messages and names are cut to fixed buffers on purpose (bounded output).
target_compile_options(bfbbubbles_core PUBLIC -Wno-format-truncation)

# The program's parts (options, analysis, tracking, output), unit-tested apart from main.c;
# the gas of the correlations comes from libbfbchem.
if(NOT TARGET bfbchem)
  message(FATAL_ERROR "bubbles/: bfbBubbles needs libbfbchem (BFB_BUILD_CHEMISTRY=ON) for its gas properties")
endif()
add_library(bfbbubbles_app STATIC src/util.c src/times.c src/options.c src/gas.c src/species.c
  src/analysis.c src/ranges.c src/tracking.c src/writer.c src/outset.c)
target_link_libraries(bfbbubbles_app PUBLIC bfbbubbles_core bfbchem)

add_executable(bfbBubbles src/main.c)
target_link_libraries(bfbBubbles PRIVATE bfbbubbles_app)
target_compile_definitions(bfbBubbles PRIVATE
  BFB_PYTHON_EXE="${BFB_PYTHON}"
  BFB_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_bubbles.py")

# OpenFOAM meshes and fields for Python (python/bfbfoam.py): the reader bfbBubbles uses.
add_library(bfbbubbles_foam SHARED src/foam_api.c src/foamio.c src/foamlist.c src/mesh.c src/label.c)
target_include_directories(bfbbubbles_foam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bfbbubbles_foam PRIVATE ZLIB::ZLIB m)
target_compile_options(bfbbubbles_foam PRIVATE -Wno-format-truncation)

# Shared library for the ctypes benchmark (benchmarks/bubbles_speed).
add_library(bfbbubbles_label SHARED src/label_api.c src/label.c)
target_include_directories(bfbbubbles_label PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_executable(test_bubbles_core tests/test_core.c)
target_link_libraries(test_bubbles_core PRIVATE bfbbubbles_core)
add_executable(test_bubbles_app tests/test_app.c)
target_link_libraries(test_bubbles_app PRIVATE bfbbubbles_app)

set(BT ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set(BWORK ${CMAKE_CURRENT_BINARY_DIR}/testcases)
set(BENV BFBBUBBLES=$<TARGET_FILE:bfbBubbles> BFB_PYTHON=${BFB_PYTHON} BFB_BUBBLES_WORK=${BWORK} PYTHONDONTWRITEBYTECODE=1)

bfb_add_test(NAME bubbles_core LABEL unit COMMAND test_bubbles_core)
bfb_add_test(NAME bubbles_fig1 LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_fig1.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_synthetic LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_synthetic.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_formats LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_formats.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_badinput LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_badinput.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_ranges LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_ranges.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_outset LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_outset.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_times LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_times_tracking.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_particles LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_particles.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_plot LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_plot.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_app LABEL unit COMMAND test_bubbles_app ${BWORK}/app)
bfb_add_test(NAME bubbles_bed_height LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_bed_height.py ENVIRONMENT ${BENV})
bfb_add_test(NAME bubbles_species_gas LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_species_gas.py ENVIRONMENT ${BENV})
# bfbfoam (Python over the C reader) and bfbSnapshots (Figs. 6-8, animation) on constructed cases
bfb_add_test(NAME bubbles_snapshots LABEL unit COMMAND ${BFB_PYTHON} ${BT}/test_snapshots.py
  ENVIRONMENT ${BENV} BFB_FOAM_LIBRARY=$<TARGET_FILE:bfbbubbles_foam>)

# Real solver output: Debian's twoPhaseEulerFoam fluidisedBed tutorial (openfoam-examples).
set(BFB_FOAM_TUTORIAL /usr/share/doc/openfoam-examples/examples/multiphase/twoPhaseEulerFoam/laminar/fluidisedBed)
if(EXISTS ${BFB_FOAM_TUTORIAL} AND EXISTS /usr/bin/twoPhaseEulerFoam)
  bfb_add_test(NAME bubbles_openfoam_tutorial LABEL integration TIMEOUT 900
    COMMAND ${BFB_PYTHON} ${BT}/test_openfoam_tutorial.py ${BFB_FOAM_TUTORIAL}
    ENVIRONMENT ${BENV})
else()
  message(STATUS "bubbles: openfoam-examples or twoPhaseEulerFoam missing; bubbles_openfoam_tutorial not registered")
endif()

# libFuzzer target built with Debian's clang (the project compiler may be gcc).
find_program(BFB_CLANG NAMES clang clang-14)
if(BFB_CLANG)
  set(FUZZ_SRC ${BT}/fuzz_parser.c src/foamio.c src/foamlist.c src/mesh.c src/label.c)
  set(FUZZ_BIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bubbles_fuzz_parser)
  add_custom_command(OUTPUT ${FUZZ_BIN}
    COMMAND ${BFB_CLANG} -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${CMAKE_CURRENT_SOURCE_DIR}/src ${FUZZ_SRC} -lz -lm -o ${FUZZ_BIN}
    DEPENDS ${FUZZ_SRC} src/foamio.h src/mesh.h src/label.h
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "libFuzzer target bubbles_fuzz_parser (clang)")
  add_custom_target(bubbles_fuzz_parser ALL DEPENDS ${FUZZ_BIN})
  # Short regression run over the seed corpus (unit) and a real fuzzing campaign (long).
  bfb_add_test(NAME bubbles_fuzz_seeds LABEL unit
    COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/run_fuzz.py ${FUZZ_BIN} ${BT}/fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeds 0)
  bfb_add_test(NAME bubbles_fuzz LABEL long TIMEOUT 1800
    COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/run_fuzz.py ${FUZZ_BIN} ${BT}/fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_long 1200)
else()
  message(STATUS "bubbles: clang not found; fuzz tests not registered (apt-get install clang)")
endif()
