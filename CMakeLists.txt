# BFBcoupling: the C libraries and tools, the LIGGGHTS styles and launcher, and their tests.
# The OpenFOAM side (foamCoupling/) is built by wmake from ./Allwmake, as OpenFOAM users expect.
cmake_minimum_required(VERSION 3.18)
project(BFBcoupling VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Installed tools find our shared libraries next to them.
set(CMAKE_BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra $<$<COMPILE_LANGUAGE:C>:-Wno-unused-parameter>)

# One switch per component, so that a developer (or a machine without a
# dependency) can build a part alone: cmake -DBFB_BUILD_LIGGGHTS=OFF ...
option(BFB_BUILD_CHEMISTRY "chemistry/: libbfbchem and bfbChem" ON)
option(BFB_BUILD_BUBBLES "bubbles/: bfbBubbles" ON)
option(BFB_BUILD_LIGGGHTS "liggghtsModels/: LIGGGHTS styles and liggghtsBFB" ON)
option(BFB_BUILD_COUPLING "foamCoupling/: C kernels of the coupling" ON)
option(BFB_BUILD_FOAM_TESTS "tests that need the wmake-built OpenFOAM side" ON)

enable_testing()
include(cmake/BFBTesting.cmake)

# Python checks and plots use Debian's interpreter, where python3-numpy & co. live,
# never whatever python3 comes first on PATH.
set(BFB_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with Debian's numpy/scipy/h5py/matplotlib")

# The shared formulas every component links (always built: libm only).
add_subdirectory(physics)
if(BFB_BUILD_CHEMISTRY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/chemistry/CMakeLists.txt)
  add_subdirectory(chemistry)
endif()
if(BFB_BUILD_BUBBLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bubbles/CMakeLists.txt)
  add_subdirectory(bubbles)
endif()
if(BFB_BUILD_LIGGGHTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/liggghtsModels/CMakeLists.txt)
  add_subdirectory(liggghtsModels)
endif()
if(BFB_BUILD_COUPLING AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/foamCoupling/CMakeLists.txt)
  add_subdirectory(foamCoupling)
endif()
add_subdirectory(tests)
