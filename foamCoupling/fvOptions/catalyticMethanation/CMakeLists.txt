# The catalyticMethanation fvOption: the library is built by wmake (foamCoupling/Allwmake);
# here its C core's unit test and the OpenFOAM cases that check the library.
if(TARGET bfbchem)
  add_executable(test_catalyticMethanation_core tests/test_bfbCellChemistry.c bfbCellChemistry.c)
  target_include_directories(test_catalyticMethanation_core PRIVATE
                             ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/include)
  target_link_libraries(test_catalyticMethanation_core PRIVATE bfbchem m)
  bfb_add_test(NAME foam_catalyticMethanation_core LABEL unit COMMAND test_catalyticMethanation_core)

  if(BFB_BUILD_FOAM_TESTS)
    # Debian's reactingFoam with libbfbCatalyticMethanation.so, in the project's environment
    set(_env ". ${PROJECT_SOURCE_DIR}/etc/bashrc &&")
    bfb_add_test(NAME foam_catalyticMethanation_closedBox LABEL integration TIMEOUT 300
      COMMAND bash -c "${_env} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/closedBox.py")
    bfb_add_test(NAME foam_catalyticMethanation_fixedBedPfr LABEL integration TIMEOUT 300
      COMMAND bash -c "${_env} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/fixedBedPfr.py")
  endif()
endif()
