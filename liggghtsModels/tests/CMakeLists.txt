add_executable(testLsd ${CMAKE_CURRENT_SOURCE_DIR}/../kernels/contact/testLsd.c)
target_include_directories(testLsd PRIVATE ${PROJECT_SOURCE_DIR}/tests/include)
target_link_libraries(testLsd PRIVATE bfbliggghtskernels)
bfb_add_test(NAME liggghts_lsd_kernel LABEL unit COMMAND testLsd)
add_executable(testRelaxation ${CMAKE_CURRENT_SOURCE_DIR}/../kernels/exchange/testRelaxation.c)
target_include_directories(testRelaxation PRIVATE ${PROJECT_SOURCE_DIR}/tests/include)
target_link_libraries(testRelaxation PRIVATE bfbliggghtskernels)
bfb_add_test(NAME liggghts_exchange_kernel LABEL unit COMMAND testRelaxation)
add_executable(testHeat ${CMAKE_CURRENT_SOURCE_DIR}/../kernels/heat/testHeat.c)
target_include_directories(testHeat PRIVATE ${PROJECT_SOURCE_DIR}/tests/include)
target_link_libraries(testHeat PRIVATE bfbliggghtskernels)
bfb_add_test(NAME liggghts_heat_kernel LABEL unit COMMAND testHeat)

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
# energy: 1000 particles, 1e5 steps, serial and 2 ranks (about 3 min on 2 idle cores)
foreach(check twobody liggghts radiation energy errors exchange)
  set(timeout 900)
  if(check STREQUAL "energy")
    set(timeout 1800)
  endif()
  bfb_add_test(NAME liggghts_heat_${check} LABEL integration TIMEOUT ${timeout}
    COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/heat.py ${check}
            --launcher $<TARGET_FILE:liggghtsBFB> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_heat_${check})
endforeach()
