# One test executable per module folder (tests/<module>/CMakeLists.txt); all registered with CTest.
# Tests read the shared corpus from COVERBAL_SHARED_DIR (../shared beside the checkout, as CI lays it out).

# coverbal_add_test(NAME MODULES module ... SOURCES file ... [LABEL label]): a GoogleTest executable linking
# those modules, its tests labelled `unit` (run again under the sanitizers) unless LABEL says otherwise.
function(coverbal_add_test name)
  cmake_parse_arguments(T "" "LABEL" "MODULES;SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  foreach(m IN LISTS T_MODULES)
    target_link_libraries(${name} PRIVATE coverbal_${m})
  endforeach()
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    COVERBAL_SHARED_DIR="${COVERBAL_SHARED_DIR}"
    COVERBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COVERBAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABEL})
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d IN LISTS test_dirs)
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
