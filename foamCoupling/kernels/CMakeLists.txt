# bfbcouplingkernels: the pure-C11 numerical core of the OpenFOAM coupling
# library (drag, heat transfer, voidage, momentum exchange, particle location).
# The wmake-built libbfbCoupling links it from ${CMAKE_BINARY_DIR}/lib.
add_library(bfbcouplingkernels SHARED
  src/bfbCommon.c
  src/bfbDrag.c
  src/bfbHeatTransfer.c
  src/bfbVoidage.c
  src/bfbExchange.c
  src/bfbLocate.c)
target_include_directories(bfbcouplingkernels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bfbcouplingkernels PUBLIC m)
set_target_properties(bfbcouplingkernels PROPERTIES
  C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Unit tests: one executable per header, a tiny assert helper, no framework.
foreach(t drag heat voidage exchange locate)
  add_executable(test_coupling_${t} tests/test_${t}.c)
  target_link_libraries(test_coupling_${t} PRIVATE bfbcouplingkernels)
  target_include_directories(test_coupling_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  bfb_add_test(NAME coupling_${t} LABEL unit COMMAND test_coupling_${t})
endforeach()
