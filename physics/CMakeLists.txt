# physics/: libbfbphysics, the formulas that more than one component needs, each defined
# once: phi and psi of an exact relaxation step (bfbPhi.h, inline), Re_p, Ar and the
# Wen-Yu U_mf (bfbFluidization.h), the LSD contact's damping, t_col and DEM step
# (bfbLsd.h), the bed surface of Eq. (31) (bfbBedProfile.h), the time average of an
# autocorrelated signal with its 95% interval (bfbTimeAverage.h). Shared: the coupling's
# kernels, the LIGGGHTS styles, bfbBubbles and OpenFOAM's bedStatistics (wmake) link it,
# and the Python scripts load it with ctypes (python/bfbphysics.py).
add_library(bfbphysics SHARED
  src/bfbFluidization.c
  src/bfbLsd.c
  src/bfbBedProfile.c
  src/bfbTimeAverage.c)
target_include_directories(bfbphysics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bfbphysics PUBLIC m)
set_target_properties(bfbphysics PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

foreach(t phi fluidization lsd bedProfile timeAverage)
  add_executable(test_physics_${t} tests/test_${t}.c)
  target_include_directories(test_physics_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/include)
  target_link_libraries(test_physics_${t} PRIVATE bfbphysics)
  bfb_add_test(NAME physics_${t} LABEL unit COMMAND test_physics_${t})
endforeach()

# The Python binding against the library it loads.
bfb_add_test(NAME physics_python LABEL unit
  COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_bfbphysics.py
  ENVIRONMENT BFB_PHYSICS_LIBRARY=$<TARGET_FILE:bfbphysics> PYTHONDONTWRITEBYTECODE=1)
# One definition of each shared formula, and no source compiled by two components.
bfb_add_test(NAME physics_one_definition LABEL unit
  COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_one_definition.py ${PROJECT_SOURCE_DIR}
  ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
