find_package(GTest REQUIRED)
include(GoogleTest)

# slammot_add_test(NAME name SOURCES ... LIBS ... [LABELS unit|integration ...])
# One GoogleTest binary per area; each test case is registered with CTest and labelled.
function(slammot_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${T_NAME} PRIVATE
    SLAMMOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLAMMOT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  slammot_set_warnings(${T_NAME})
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# One folder per area (tests/<area>/CMakeLists.txt), added when present.
file(GLOB SLAMMOT_TEST_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SLAMMOT_TEST_AREAS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
