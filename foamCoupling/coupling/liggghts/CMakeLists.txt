# liggghtsInstance (the coupling's LIGGGHTS, free of OpenFOAM headers) in a test of its own:
# the restart write between the coupling's 'run ... pre no' chunks, on 2 ranks.
add_executable(bfbTestWriteInPlace tests/testWriteInPlace.cpp liggghtsInstance.C)
target_include_directories(bfbTestWriteInPlace PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/include)
target_link_libraries(bfbTestWriteInPlace PRIVATE bfbliggghts)
target_compile_options(bfbTestWriteInPlace PRIVATE -Wno-unused-parameter -Wno-deprecated-copy)
bfb_add_test(NAME coupling_write_in_place LABEL integration
  COMMAND bash -c "rm -rf work_write_in_place && mkdir -p work_write_in_place && exec mpirun --oversubscribe -np 2 $<TARGET_FILE:bfbTestWriteInPlace> ${CMAKE_CURRENT_SOURCE_DIR}/tests/in.writeInPlace work_write_in_place"
  ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
