# Unit tests of the C kernels: one executable each, no LIGGGHTS.
function(bfb_kernel_test exe source test)
  add_executable(${exe} ${CMAKE_CURRENT_SOURCE_DIR}/../kernels/${source})
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests/include)
  target_link_libraries(${exe} PRIVATE bfbliggghtskernels)
  bfb_add_test(NAME ${test} LABEL unit COMMAND ${exe})
endfunction()
bfb_kernel_test(testRelaxation exchange/testRelaxation.c liggghts_exchange_kernel)
bfb_kernel_test(testHeat heat/testHeat.c liggghts_heat_kernel)
bfb_kernel_test(testPairList heat/testPairList.c liggghts_heat_pair_list)
bfb_kernel_test(testHeatPairs heat/testHeatPairs.c liggghts_heat_pairs)
bfb_kernel_test(testRestartFile restart/testRestartFile.c liggghts_restart_file)
bfb_kernel_test(testFixArgs args/testFixArgs.c liggghts_fix_args)
bfb_kernel_test(testLsdContacts contact/testLsdContacts.c liggghts_lsd_contacts)
bfb_kernel_test(testSphereIntegrate integrate/testSphereIntegrate.c liggghts_sphere_integrate)
bfb_kernel_test(testExchangeInputs exchange/testExchangeInputs.c liggghts_exchange_inputs)

# Real LIGGGHTS runs through liggghtsBFB (Debian's python3 with numpy reads the output).
set(BFB_LIGGGHTS_EXE /usr/bin/liggghts CACHE FILEPATH "Debian's LIGGGHTS, the reference for liggghtsBFB")
foreach(check headon wall oblique guard plain mpi equivalent history integrate)
  bfb_add_test(NAME liggghts_lsd_${check} LABEL integration
    COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/collisions.py ${check}
            --launcher $<TARGET_FILE:liggghtsBFB> --liggghts ${BFB_LIGGGHTS_EXE}
            --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_${check})
endforeach()
foreach(check momentum gravity explicit heat noise errors selfintegrate)
  bfb_add_test(NAME liggghts_exchange_${check} LABEL integration
    COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/exchange.py ${check}
            --launcher $<TARGET_FILE:liggghtsBFB> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_exchange_${check})
endforeach()
# read_restart / write_restart: checked and atomic (bfbRestartCommands.h)
foreach(check write cut messages)
  bfb_add_test(NAME liggghts_restart_${check} LABEL integration
    COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/restarts.py ${check}
            --launcher $<TARGET_FILE:liggghtsBFB> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_restart_${check})
endforeach()
# Bad inputs to the three styles, output redirected to a file, serial and mpirun -np 2 (about a minute)
bfb_add_test(NAME liggghts_bad_inputs LABEL integration TIMEOUT 600
  COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/badinputs.py tally
          --launcher $<TARGET_FILE:liggghtsBFB> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_bad_inputs)
# energy: 1000 particles, 1e5 steps, serial and 2 ranks (about 3 min on 2 idle cores)
foreach(check twobody liggghts radiation energy errors exchange simd stiffness)
  set(timeout 900)
  if(check STREQUAL "energy")
    set(timeout 1800)
  endif()
  bfb_add_test(NAME liggghts_heat_${check} LABEL integration TIMEOUT ${timeout}
    COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/heat.py ${check}
            --launcher $<TARGET_FILE:liggghtsBFB> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_heat_${check})
endforeach()

# libFuzzer target of the fix argument parsers, built with Debian's clang (the project
# compiler may be gcc); run by the fuzz runner the other parsers use.
find_program(BFB_CLANG NAMES clang clang-14)
set(BFB_FUZZ_RUNNER ${PROJECT_SOURCE_DIR}/tests/python/run_fuzz.py)
if(BFB_CLANG)
  set(ARGS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../kernels/args)
  set(ARGS_FUZZ_SRC ${ARGS_DIR}/fuzzFixArgs.c ${ARGS_DIR}/bfbFixArgs.c ${ARGS_DIR}/bfbExchangeArgs.c
                    ${ARGS_DIR}/bfbContactLsdArgs.c ${ARGS_DIR}/bfbHeatGranArgs.c
                    ${ARGS_DIR}/bfbNveSphereArgs.c)
  set(ARGS_FUZZ_BIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/liggghts_fuzz_fix_args)
  add_custom_command(OUTPUT ${ARGS_FUZZ_BIN}
    COMMAND ${BFB_CLANG} -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${ARGS_DIR} -I${ARGS_DIR}/../exchange ${ARGS_FUZZ_SRC} -lm -o ${ARGS_FUZZ_BIN}
    DEPENDS ${ARGS_FUZZ_SRC} ${ARGS_DIR}/bfbFixArgs.h ${ARGS_DIR}/bfbFixArgsShared.h
            ${ARGS_DIR}/../exchange/bfbExchangeInputs.h
    COMMENT "libFuzzer target liggghts_fuzz_fix_args (clang)")
  add_custom_target(liggghts_fuzz_fix_args ALL DEPENDS ${ARGS_FUZZ_BIN})
  # Replays the seed corpus (unit) and fuzzes from it (long).
  bfb_add_test(NAME liggghts_fix_args_fuzz_seeds LABEL unit
    COMMAND ${BFB_PYTHON} ${BFB_FUZZ_RUNNER} ${ARGS_FUZZ_BIN} ${ARGS_DIR}/fuzz_corpus
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_fix_args_seeds 0)
  bfb_add_test(NAME liggghts_fix_args_fuzz LABEL long TIMEOUT 1800
    COMMAND ${BFB_PYTHON} ${BFB_FUZZ_RUNNER} ${ARGS_FUZZ_BIN} ${ARGS_DIR}/fuzz_corpus
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_fix_args_long 1200)
else()
  message(STATUS "liggghtsModels: clang not found; fuzz tests of the fix arguments not registered")
endif()
