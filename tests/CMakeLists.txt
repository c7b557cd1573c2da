find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests (paths to data, Jacobian checker, ...).
add_library(coral_test_support INTERFACE)
target_include_directories(coral_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(coral_test_support INTERFACE
  CORAL_SHARED_DATA="${CORAL_SHARED_DATA}"
  CORAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CORAL_BINARY_DIR="${CMAKE_BINARY_DIR}")

# coral_gtest(<name> LABEL <label> LIBS <libs...>): one executable from all .cpp files of a folder.
function(coral_gtest name)
  cmake_parse_arguments(T "" "LABEL;DIR" "LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${T_DIR}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${T_LIBS} coral_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module core io env hydro post lines freq report connect sim)
  coral_gtest(unit_${module} LABEL unit DIR ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module} LIBS coral_${module})
endforeach()
set(verification_libs coral_freq coral_hydro coral_env coral_io coral_post coral_lines)
foreach(optional coral_connect coral_sim coral_app_common)  # app_common: the case -> model builders
  if(TARGET ${optional})
    list(APPEND verification_libs ${optional})
  endif()
endforeach()
coral_gtest(verification_tests LABEL verification DIR ${CMAKE_CURRENT_SOURCE_DIR}/verification
            LIBS ${verification_libs})

# CLI tests: shell scripts run against the built tools.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${cli_tests})
  get_filename_component(tname ${script} NAME_WE)
  add_test(NAME cli.${tname} COMMAND bash ${script})
  set_tests_properties(cli.${tname} PROPERTIES LABELS cli
    ENVIRONMENT "CORAL_BIN=${CMAKE_BINARY_DIR}/bin;CORAL_SOURCE_DIR=${CMAKE_SOURCE_DIR};CORAL_SHARED_DATA=${CORAL_SHARED_DATA}")
endforeach()

# Regression cases: tests/regression/<case>/run.sh compares a tool run with stored baselines.
file(GLOB regression_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*/run.sh)
foreach(script ${regression_cases})
  get_filename_component(dir ${script} DIRECTORY)
  get_filename_component(cname ${dir} NAME)
  add_test(NAME regression.${cname} COMMAND bash ${script})
  set_tests_properties(regression.${cname} PROPERTIES LABELS regression
    ENVIRONMENT "CORAL_BIN=${CMAKE_BINARY_DIR}/bin;CORAL_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endforeach()
