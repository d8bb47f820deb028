# chemistry/: libbfbchem (C11 thermochemistry of the methanation bed), the bfbChem CLI,
# their tests, and a sanitizer (ASan + UBSan) build of the same tests.
set(BFBCHEM_SOURCES
  src/core.c src/parse.c src/thermo.c src/kinetics.c src/equil.c src/integrate.c
  src/integrate_cvode.c)
set(BFBCHEM_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# SUNDIALS CVODE (Debian libsundials-dev, 6.x) for the second integrator backend.
option(BFB_CHEM_WITH_CVODE "libbfbchem: build the CVODE backend" ON)
set(BFBCHEM_CVODE_LIBS "")
if(BFB_CHEM_WITH_CVODE)
  find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h)
  find_library(SUNDIALS_CVODE_LIB sundials_cvode)
  find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial)
  find_library(SUNDIALS_SUNMATDENSE_LIB sundials_sunmatrixdense)
  find_library(SUNDIALS_SUNLSDENSE_LIB sundials_sunlinsoldense)
  if(SUNDIALS_INCLUDE_DIR AND SUNDIALS_CVODE_LIB AND SUNDIALS_NVECSERIAL_LIB
     AND SUNDIALS_SUNMATDENSE_LIB AND SUNDIALS_SUNLSDENSE_LIB)
    set(BFBCHEM_CVODE_LIBS ${SUNDIALS_CVODE_LIB} ${SUNDIALS_SUNLSDENSE_LIB}
        ${SUNDIALS_SUNMATDENSE_LIB} ${SUNDIALS_NVECSERIAL_LIB})
    message(STATUS "libbfbchem: CVODE backend from ${SUNDIALS_CVODE_LIB}")
  else()
    message(FATAL_ERROR "libbfbchem: SUNDIALS CVODE not found (apt-get install libsundials-dev), "
                        "or configure with -DBFB_CHEM_WITH_CVODE=OFF")
  endif()
endif()

function(bfbchem_setup_target tgt)
  target_include_directories(${tgt} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_definitions(${tgt} PRIVATE _POSIX_C_SOURCE=200809L
                             BFBCHEM_DEFAULT_DATA_DIR="${BFBCHEM_DATA_DIR}")
  if(BFBCHEM_CVODE_LIBS)
    target_compile_definitions(${tgt} PRIVATE BFBCHEM_HAVE_CVODE=1)
    target_include_directories(${tgt} PRIVATE ${SUNDIALS_INCLUDE_DIR})
    target_link_libraries(${tgt} PRIVATE ${BFBCHEM_CVODE_LIBS})
  endif()
  target_link_libraries(${tgt} PUBLIC m)
endfunction()

add_library(bfbchem SHARED ${BFBCHEM_SOURCES})
bfbchem_setup_target(bfbchem)
set_target_properties(bfbchem PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
                      PUBLIC_HEADER include/bfbchem.h)

set(BFBCHEM_CLI_SOURCES tools/bfbChem.c tools/bfbchem_cli_options.c tools/bfbchem_cli_run.c)
add_executable(bfbChem ${BFBCHEM_CLI_SOURCES})
target_link_libraries(bfbChem PRIVATE bfbchem)

# ---- sanitizer build: the same sources and tests under ASan + UBSan ------------------
option(BFB_CHEM_SANITIZE "chemistry: also build and run the tests under ASan+UBSan" ON)
set(BFBCHEM_SAN_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
if(BFB_CHEM_SANITIZE)
  add_library(bfbchem_san STATIC ${BFBCHEM_SOURCES})
  bfbchem_setup_target(bfbchem_san)
  target_compile_options(bfbchem_san PRIVATE ${BFBCHEM_SAN_FLAGS})
  target_link_options(bfbchem_san PUBLIC -fsanitize=address,undefined)
  add_executable(bfbChem_san ${BFBCHEM_CLI_SOURCES})
  target_compile_options(bfbChem_san PRIVATE ${BFBCHEM_SAN_FLAGS})
  target_link_libraries(bfbChem_san PRIVATE bfbchem_san)
endif()
set(BFBCHEM_SAN_ENV
  "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1"
  "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")

# ---- tests ----------------------------------------------------------------------------
# name / label / sanitizer label (all run in well under a second, also under ASan)
set(BFBCHEM_TESTS
  "thermo\;unit\;unit"
  "transport\;unit\;unit"
  "parser\;unit\;unit"
  "kinetics\;unit\;unit"
  "equilibrium\;unit\;unit"
  "integrator\;unit\;unit"
  "stiff\;unit\;unit"
  "cell_thermal\;unit\;unit")
foreach(entry ${BFBCHEM_TESTS})
  list(GET entry 0 t)
  list(GET entry 1 lab)
  list(GET entry 2 slab)
  add_executable(chem_test_${t} tests/test_${t}.c)
  target_link_libraries(chem_test_${t} PRIVATE bfbchem)
  target_compile_definitions(chem_test_${t} PRIVATE _POSIX_C_SOURCE=200809L
                             BFBCHEM_TEST_DATA_DIR="${BFBCHEM_DATA_DIR}")
  bfb_add_test(NAME chem_${t} LABEL ${lab} COMMAND chem_test_${t})
  if(BFB_CHEM_SANITIZE)
    add_executable(chem_test_${t}_san tests/test_${t}.c)
    target_compile_options(chem_test_${t}_san PRIVATE ${BFBCHEM_SAN_FLAGS})
    target_link_libraries(chem_test_${t}_san PRIVATE bfbchem_san)
    target_compile_definitions(chem_test_${t}_san PRIVATE _POSIX_C_SOURCE=200809L
                               BFBCHEM_TEST_DATA_DIR="${BFBCHEM_DATA_DIR}")
    bfb_add_test(NAME chem_san_${t} LABEL ${slab} COMMAND chem_test_${t}_san
                 ENVIRONMENT ${BFBCHEM_SAN_ENV})
  endif()
endforeach()

bfb_add_test(NAME chem_cli LABEL unit
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_cli.sh $<TARGET_FILE:bfbChem> ${BFB_PYTHON}
          $<TARGET_FILE:bfbchem>)
if(BFB_CHEM_SANITIZE)
  bfb_add_test(NAME chem_san_cli LABEL unit
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_cli.sh $<TARGET_FILE:bfbChem_san> ${BFB_PYTHON}
            $<TARGET_FILE:bfbchem>
    ENVIRONMENT ${BFBCHEM_SAN_ENV})
endif()

# bfbChem's command line run on bad input: every case must end in a named error.
bfb_add_test(NAME chem_cli_badinput LABEL unit
  COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_cli_badinput.py $<TARGET_FILE:bfbChem>
          ${BFBCHEM_DATA_DIR})

# libFuzzer target of bfbChem's command line, built with Debian's clang (the project
# compiler may be gcc) from the same sources, without the CVODE backend (bfbChem does not
# use it). A short replay of the seeds (unit) and a fuzzing campaign (long).
find_program(BFB_CLANG NAMES clang clang-14)
if(BFB_CLANG)
  set(CHEM_FUZZ_SRC tests/fuzz_cli.c tools/bfbchem_cli_options.c tools/bfbchem_cli_run.c ${BFBCHEM_SOURCES})
  set(CHEM_FUZZ_BIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/chem_fuzz_cli)
  add_custom_command(OUTPUT ${CHEM_FUZZ_BIN}
    COMMAND ${BFB_CLANG} -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -D_POSIX_C_SOURCE=200809L "-DBFBCHEM_DEFAULT_DATA_DIR=\"${BFBCHEM_DATA_DIR}\""
            "-DBFBCHEM_FUZZ_DATA_DIR=\"${BFBCHEM_DATA_DIR}\"" -Iinclude -Isrc -Itools ${CHEM_FUZZ_SRC} -lm
            -o ${CHEM_FUZZ_BIN}
    DEPENDS ${CHEM_FUZZ_SRC} include/bfbchem.h src/bfbchem_internal.h src/integrate_ode.h tools/bfbchem_cli.h
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "libFuzzer target chem_fuzz_cli (clang)" VERBATIM)
  add_custom_target(chem_fuzz_cli ALL DEPENDS ${CHEM_FUZZ_BIN})
  set(CHEM_FUZZ_OPTIONS -dict=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz_cli.dict -max_len=4096)
  bfb_add_test(NAME chem_fuzz_cli_seeds LABEL unit
    COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/run_fuzz.py ${CHEM_FUZZ_BIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeds 0 ${CHEM_FUZZ_OPTIONS})
  bfb_add_test(NAME chem_fuzz_cli LABEL long TIMEOUT 1800
    COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/run_fuzz.py ${CHEM_FUZZ_BIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_long 1200 ${CHEM_FUZZ_OPTIONS})
else()
  message(STATUS "chemistry: clang not found; chem_fuzz_cli not registered (apt-get install clang)")
endif()

# OpenFOAM's chemkinToFoam reads the shipped chem.inp + therm.dat (when OpenFOAM is installed).
find_program(BFB_CHEMKINTOFOAM chemkinToFoam)
if(BFB_CHEMKINTOFOAM)
  bfb_add_test(NAME chem_chemkinToFoam LABEL unit
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_chemkinToFoam.sh $<TARGET_FILE:bfbChem>
            ${BFB_CHEMKINTOFOAM} ${BFBCHEM_DATA_DIR})
endif()

# The work-precision benchmark is a program, not a timed test; it is built here so that
# benchmarks/chemistry_work_precision/run.sh finds it next to bfbChem.
if(BFBCHEM_CVODE_LIBS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../benchmarks/chemistry_work_precision/wp_bench.c)
  add_executable(bfbChemWorkPrecision ${CMAKE_CURRENT_SOURCE_DIR}/../benchmarks/chemistry_work_precision/wp_bench.c)
  target_link_libraries(bfbChemWorkPrecision PRIVATE bfbchem)
  target_compile_definitions(bfbChemWorkPrecision PRIVATE _POSIX_C_SOURCE=200809L)
  bfb_add_test(NAME chem_work_precision LABEL long
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../benchmarks/chemistry_work_precision/run.sh $<TARGET_FILE:bfbChemWorkPrecision>)
endif()
