cmake_minimum_required(VERSION 3.25)
project(polyview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # static libraries also go into the image module
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYVIEW_BUILD_TESTS "Build unit and golden tests" ON)
option(POLYVIEW_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(POLYVIEW_BUILD_PYTHON "Build the Python module (python/, docs/PYTHON.md; needs pybind11-dev)" ON)
# An instrumented extension cannot load into an uninstrumented python3 (the ASan runtime must come
# first): sanitizer and fuzzing builds leave the module and its tests out.
if(POLYVIEW_SANITIZE OR POLYVIEW_FUZZ)
  set(POLYVIEW_BUILD_PYTHON OFF)
endif()
# AddressSanitizer + UndefinedBehaviorSanitizer over everything (scripts/test-sanitized.sh).
option(POLYVIEW_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(POLYVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(POLYVIEW_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; instruments every library)" OFF)

# Every dependency through find_package or pkg-config (all from Debian 12).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(GLCOREARB_INCLUDE_DIR GL/glcorearb.h REQUIRED)  # header only; functions are loaded at run time
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED CONFIG)  # libembree-dev: ray casting (lib/mesh/ray_caster.cpp)
find_package(Qhull REQUIRED CONFIG)     # libqhull-dev: the spherical triangulation of object movie views (lib/ibr)
# libopencv-dev: contact sheets (resizing, label text) and image warps (core, imgproc); SGBM
# (calib3d) and, from libopencv-contrib-dev, the global smoother (ximgproc) for disparity (lib/ibr).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d ximgproc)

# A fuzzing build is its own build tree (docs/FUZZING.md): every library, the image module
# included, gets coverage instrumentation for libFuzzer and the ASan and UBSan checks; the
# harnesses in tests/fuzz add libFuzzer's main. A UBSan report stops the run like a crash.
if(POLYVIEW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POLYVIEW_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings as an interface target, not global flags.
add_library(polyview_warnings INTERFACE)
target_compile_options(polyview_warnings INTERFACE -Wall -Wextra -Wshadow -Wno-missing-field-initializers)

add_subdirectory(shaders)
add_subdirectory(lib)
add_subdirectory(cli)
if(POLYVIEW_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The test data's folder, as scripts/fetch-data.sh and the scene loader default it (scene/data_folder.h):
# POLYVIEW_DATA, else ${XDG_CACHE_HOME:-$HOME/.cache}/polyview-data.
if(NOT "$ENV{POLYVIEW_DATA}" STREQUAL "")
  set(_polyview_data "$ENV{POLYVIEW_DATA}")
elseif(NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
  set(_polyview_data "$ENV{XDG_CACHE_HOME}/polyview-data")
else()
  set(_polyview_data "$ENV{HOME}/.cache/polyview-data")
endif()
set(POLYVIEW_DATA_DIR "${_polyview_data}" CACHE PATH "Third-party test data cache (scripts/fetch-data.sh)")
if(POLYVIEW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests/unit)
  add_subdirectory(tests/golden)
  add_subdirectory(tests/slurm)
  add_subdirectory(tests/bad_inputs)
  add_subdirectory(tests/output_safety)
  add_subdirectory(tests/scripts)
  add_subdirectory(tests/schema)
  add_subdirectory(tests/install)
  if(POLYVIEW_BUILD_PYTHON)
    add_subdirectory(tests/python)
  endif()
endif()
if(POLYVIEW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(POLYVIEW_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
