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

# -fno-math-errno: nothing reads errno, and it lets sqrt and friends compile to single instructions.
add_compile_options(-Wall -Wextra -Werror -fno-math-errno)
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

# The engine: one static library per module (src/<module>/), each linking only the modules below it, and
# `coverbal`, the library users link, bringing them all. Data files of data/ are compiled in.
add_library(coverbal_data STATIC)
target_include_directories(coverbal_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
coverbal_embed_data(coverbal_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
# The lowest layer every module links: the embedded data and the names of the public enumerations.
target_sources(coverbal_data PRIVATE src/common/embedded_data.cpp src/common/json_reader.cpp src/common/timeline_names.cpp)
target_include_directories(coverbal_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# coverbal_module(NAME SOURCES ... [DEPS module ...] [LIBS target ...]) defines coverbal_<NAME>.
function(coverbal_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;LIBS" ${ARGN})
  add_library(coverbal_${name} STATIC ${M_SOURCES})
  target_include_directories(coverbal_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(coverbal_${name} PUBLIC coverbal_data Eigen3::Eigen ${M_LIBS})
  foreach(d IN LISTS M_DEPS)
    target_link_libraries(coverbal_${name} PUBLIC coverbal_${d})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY COVERBAL_MODULES coverbal_${name})
endfunction()

# ../shared (a sibling of the checkout, as CI lays it out) holds the corpus the tests and benchmarks read.
get_filename_component(_shared ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
set(COVERBAL_SHARED_DIR ${_shared} CACHE PATH "The shared folder holding corpus/ and paper/")

add_subdirectory(src)
add_library(coverbal INTERFACE)
add_library(coverbal::coverbal ALIAS coverbal)
get_property(_modules GLOBAL PROPERTY COVERBAL_MODULES)
target_link_libraries(coverbal INTERFACE ${_modules})
add_subdirectory(src/cli)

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
