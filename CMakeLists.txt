cmake_minimum_required(VERSION 3.25)
project(coverbal VERSION 0.1.0 DESCRIPTION "Synchronized speech and gesture for virtual humans" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(COVERBAL_TESTS "Build the tests" ON)
option(COVERBAL_BENCH "Build coverbal-bench (Google Benchmark)" ON)
option(COVERBAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COVERBAL_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# Off by default: a user's newer or older compiler may warn where ours does not, and that must not break
# their build. CI turns it on (.ci/run).
option(COVERBAL_WERROR "Treat compiler warnings as errors" OFF)

# -fno-math-errno: nothing reads errno, and it lets sqrt and friends compile to single instructions.
set(_warnings -Wall -Wextra)
if(COVERBAL_WERROR)
  list(APPEND _warnings -Werror)
endif()
add_compile_options(${_warnings} -fno-math-errno)
if(COVERBAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC 12's sanitizer instrumentation makes -Wmaybe-uninitialized report false positives inside libstdc++
  # (std::regex, std::function); the normal build keeps the warning as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
find_package(TinyGLTF QUIET)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(EmbedData)
include(GNUInstallDirs)

# libcoverbal is static unless -DBUILD_SHARED_LIBS=ON; a shared one is linked from the modules' objects,
# which must then be position independent.
if(BUILD_SHARED_LIBS)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Compiling inside the tree: the module headers of src/ and the header-only libraries they include. Never
# part of an installed interface (the targets that link it are not installed).
add_library(coverbal_internal INTERFACE)
target_include_directories(coverbal_internal INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(coverbal_internal INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)

# The engine is built as one static library per module (src/<module>/), each linking only the modules below
# it: the tests link the module they test. The libraries a program links are made of the same objects:
# `coverbal` (the engine: the embedded data and the core modules) and `coverbal_writers` (the file writers,
# the avatar and the viewer: the modules marked WRITERS). Data files of data/ are compiled in.
add_library(coverbal_data STATIC)
target_link_libraries(coverbal_data PUBLIC coverbal_internal)
coverbal_embed_data(coverbal_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
# The lowest layer every module links: the embedded data and the names of the public enumerations.
target_sources(coverbal_data PRIVATE src/common/embedded_data.cpp src/common/json_reader.cpp src/common/read_input.cpp
  src/common/timeline_names.cpp src/common/utf8.cpp src/common/spec_names.cpp src/common/curve_shape.cpp)
target_include_directories(coverbal_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The definitions of the public headers' helpers (spec.h).
target_sources(coverbal_data PRIVATE src/common/spec.cpp)

# coverbal_module(NAME [WRITERS] SOURCES ... [DEPS module ...] [LIBS target ...]) defines coverbal_<NAME>,
# part of `coverbal`, or of `coverbal_writers` with WRITERS.
function(coverbal_module name)
  cmake_parse_arguments(M "WRITERS" "" "SOURCES;DEPS;LIBS" ${ARGN})
  add_library(coverbal_${name} STATIC ${M_SOURCES})
  target_link_libraries(coverbal_${name} PUBLIC coverbal_data coverbal_internal ${M_LIBS})
  foreach(d IN LISTS M_DEPS)
    target_link_libraries(coverbal_${name} PUBLIC coverbal_${d})
  endforeach()
  set_property(TARGET coverbal_${name} PROPERTY COVERBAL_DEPS ${M_DEPS})
  if(M_WRITERS)
    set_property(GLOBAL APPEND PROPERTY COVERBAL_WRITER_MODULES ${name})
  else()
    set_property(GLOBAL APPEND PROPERTY COVERBAL_CORE_MODULES ${name})
  endif()
endfunction()

# ../shared (a sibling of the checkout, as CI lays it out) holds the corpus the tests and benchmarks read.
get_filename_component(_shared ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
set(COVERBAL_SHARED_DIR ${_shared} CACHE PATH "The shared folder holding corpus/ and paper/")

add_subdirectory(src)
get_property(_core GLOBAL PROPERTY COVERBAL_CORE_MODULES)
get_property(_writers GLOBAL PROPERTY COVERBAL_WRITER_MODULES)
foreach(m IN LISTS _core)
  get_property(_deps TARGET coverbal_${m} PROPERTY COVERBAL_DEPS)
  foreach(d IN LISTS _deps)
    if(d IN_LIST _writers)
      message(FATAL_ERROR "coverbal: the engine module ${m} depends on ${d}, a writer (mark ${m} WRITERS)")
    endif()
  endforeach()
endforeach()

# coverbal (coverbal::coverbal): the engine, everything include/coverbal/ declares. The public headers
# include no third-party header, so its dependencies are private: a static archive only passes on what
# its link needs (pugixml, espeak-ng, threads), found again by the installed package config.
list(TRANSFORM _core PREPEND "$<TARGET_OBJECTS:coverbal_" OUTPUT_VARIABLE _core_objects)
list(TRANSFORM _core_objects APPEND ">")
add_library(coverbal $<TARGET_OBJECTS:coverbal_data> ${_core_objects})
add_library(coverbal::coverbal ALIAS coverbal)
target_include_directories(coverbal PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(coverbal PUBLIC cxx_std_20)
target_link_libraries(coverbal PRIVATE pugixml::pugixml PkgConfig::ESPEAK_NG Threads::Threads)
set_target_properties(coverbal PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# coverbal_writers (coverbal::writers): BVH, WAV, glTF with the avatar, timeline JSON, SVG, the viewer and
# offline rendering, for the command line and the benchmarks; not installed (its headers live in src/).
list(TRANSFORM _writers PREPEND "$<TARGET_OBJECTS:coverbal_" OUTPUT_VARIABLE _writer_objects)
list(TRANSFORM _writer_objects APPEND ">")
add_library(coverbal_writers STATIC ${_writer_objects})
add_library(coverbal::writers ALIAS coverbal_writers)
target_link_libraries(coverbal_writers PUBLIC coverbal coverbal_internal PRIVATE TinyGLTF::TinyGLTF)

add_subdirectory(src/cli)
include(CoverbalInstall)

if(COVERBAL_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(COVERBAL_BENCH AND NOT COVERBAL_SANITIZE)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(COVERBAL_FUZZ)
  add_subdirectory(fuzz)
endif()
