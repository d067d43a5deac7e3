# Helpers that give every target of egotask the same compile options.
#
#   egotask_add_library(NAME SRCS a.cc b.cc [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#   egotask_add_executable(NAME SRCS ... [DEPS ...])
#   egotask_add_test(NAME SRCS ... [DEPS ...] [LABELS ...] [TIMEOUT s] [COST s])
#
# Tests are named "<folder>/<name>" in ctest, e.g. "geometry/se3_test".

function(egotask_set_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                            -Wnon-virtual-dtor -Wno-deprecated-enum-enum-conversion)
  if(EGOTASK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(EGOTASK_SANITIZE OR EGOTASK_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    # GCC's flow analysis misreads the instrumented code at -O2 (false
    # "may be used uninitialized" in std::variant moves); the warning is
    # checked by the plain build.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
  if(EGOTASK_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  if(EGOTASK_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()

function(egotask_add_library name)
  cmake_parse_arguments(ARG "" "" "SRCS;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SRCS})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  egotask_set_options(${name})
endfunction()

function(egotask_add_executable name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  egotask_set_options(${name})
endfunction()

function(egotask_add_test name)
  if(NOT EGOTASK_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT;COST" "SRCS;DEPS;LABELS" ${ARGN})
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(target ${folder}_${name})
  add_executable(${target} ${ARG_SRCS})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  egotask_set_options(${target})
  add_test(NAME ${folder}/${name} COMMAND ${target})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # Instrumented code runs several times slower: so does every time limit.
  if(EGOTASK_SANITIZE OR EGOTASK_TSAN)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 4")
  endif()
  # Tests find the shared data folder and the egotask binary through the environment.
  set_tests_properties(${folder}/${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "EGOTASK_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data;EGOTASK_BIN=$<TARGET_FILE:egotask>"
    LABELS "${ARG_LABELS}")
  # ctest -j starts the costliest tests first: with no timings of an earlier
  # run (a clean build folder) the longest would otherwise start last and
  # run alone at the end.
  if(ARG_COST)
    set_tests_properties(${folder}/${name} PROPERTIES COST ${ARG_COST})
  endif()
endfunction()
