# The frontBackWallHeat fvOption: the library is built by wmake (foamCoupling/Allwmake);
# here the unit test of its C core.  Its OpenFOAM case is tests/verification/frontBackWalls.py
# (it needs the coupled solver).
add_executable(test_frontBackWallHeat_core tests/test_bfbWallHeat.c bfbWallHeat.c)
target_include_directories(test_frontBackWallHeat_core PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/include)
target_link_libraries(test_frontBackWallHeat_core PRIVATE m)
bfb_add_test(NAME foam_frontBackWallHeat_core LABEL unit COMMAND test_frontBackWallHeat_core)
