cmake_minimum_required(VERSION 3.20)
project(ilumina VERSION 0.1.0 LANGUAGES C)

# ilumina: the OpenGL 1.x fixed-function pipeline in software, C11.
# Build types: Release/Debug as usual; -DILUMINA_SANITIZE=ON builds everything
# with ASan+UBSan (the test suite runs a second tree configured that way).

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(ILUMINA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ILUMINA_TSAN "Build with ThreadSanitizer" OFF)
option(ILUMINA_FUZZ "Build with clang's libFuzzer, ASan and UBSan (the fuzz target tests/fuzz/fuzz_gl)" OFF)
option(ILUMINA_MESA_TESTS "Build the differential tests against Mesa's libOSMesa" ON)
option(ILUMINA_REQUIRE_MESA "Fail the configuration if Mesa's libOSMesa is missing" OFF)

include(GNUInstallDirs)

# Determinism: no contraction into FMA, no fast-math (never passed), and no
# errno-setting libm calls, so sqrt is the correctly rounded instruction and
# the library imports no libm function at all (tests/unit/test_exports.sh).
# Do not add -fno-fast-math: it resets -fno-math-errno.
add_compile_options(-Wall -Wextra -Werror -ffp-contract=off -fno-math-errno)
# GCC 12's SLP vectorizer (-O2) turns (double)(float)x into x, dropping the
# rounding to float (tests/unit/test_compiler_rounding.c reproduces it). The
# library relies on that rounding to store GL state as float, so the pass is
# off; SIMD kernels are written by hand, not left to the auto-vectorizer.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()
if(ILUMINA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ILUMINA_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ILUMINA_FUZZ needs clang (CC=clang): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ILUMINA_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_path(ILUMINA_SYSTEM_GL_INCLUDE GL/gl.h)
if(NOT ILUMINA_SYSTEM_GL_INCLUDE)
  message(FATAL_ERROR "GL/gl.h not found: apt-get install libgl-dev")
endif()
# The system's <GL/osmesa.h> where present, otherwise the project's own.
find_path(ILUMINA_SYSTEM_OSMESA_INCLUDE GL/osmesa.h)
if(ILUMINA_SYSTEM_OSMESA_INCLUDE)
  set(ILUMINA_OSMESA_INCLUDE "")
else()
  set(ILUMINA_OSMESA_INCLUDE ${CMAKE_SOURCE_DIR}/compat)
endif()

# The Khronos registry: every GL and GLX prototype, for the generated
# command table (tools/gen_commands.py, src/entry/).
find_file(ILUMINA_GL_XML gl.xml PATHS /usr/share/khronos-api NO_DEFAULT_PATH)
find_file(ILUMINA_GLX_XML glx.xml PATHS /usr/share/khronos-api NO_DEFAULT_PATH)
if(NOT ILUMINA_GL_XML OR NOT ILUMINA_GLX_XML)
  message(FATAL_ERROR "gl.xml or glx.xml (the Khronos registry) not found: apt-get install khronos-api")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Xlib for GLX (libGL.so.1); without it only libOSMesa is built.
find_package(X11)

# libpng for the gallery (and its test); without it only the text lesson builds.
find_package(PNG)

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(src)
add_subdirectory(examples)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
