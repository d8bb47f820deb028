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

# Real LIGGGHTS runs through liggghtsBFB (Debian's python3 with numpy reads the output).
set(BFB_LIGGGHTS_EXE /usr/bin/liggghts CACHE FILEPATH "Debian's LIGGGHTS, the reference for liggghtsBFB")
foreach(check headon wall oblique guard plain mpi)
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
# energy: 1000 particles, 1e5 steps, serial and 2 ranks (about 3 min on 2 idle cores)
foreach(check twobody liggghts radiation energy errors exchange simd)
  set(timeout 900)
  if(check STREQUAL "energy")
    set(timeout 1800)
  endif()
  bfb_add_test(NAME liggghts_heat_${check} LABEL integration TIMEOUT ${timeout}
    COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/heat.py ${check}
            --launcher $<TARGET_FILE:liggghtsBFB> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_heat_${check})
endforeach()
