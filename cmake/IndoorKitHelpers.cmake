# indoorkit_add_library(NAME <name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates indoorkit_<name> with the alias indoorkit::<name>, include/ as its public include dir.
function(indoorkit_add_library)
  cmake_parse_arguments(A "" "NAME" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS;HEADERS" ${ARGN})
  set(target indoorkit_${A_NAME})
  add_library(${target} STATIC ${A_SOURCES})
  add_library(indoorkit::${A_NAME} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${A_PUBLIC_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  indoorkit_warnings(${target})
  if(INDOORKIT_HEADER_CHECK AND A_HEADERS)
    # Every public header must compile on its own (libosmium's BUILD_HEADERS).
    set(check_sources "")
    foreach(h ${A_HEADERS})
      string(MAKE_C_IDENTIFIER ${h} id)
      set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cc)
      file(WRITE ${src}.in "#include \"${h}\"\n")
      configure_file(${src}.in ${src} COPYONLY)
      list(APPEND check_sources ${src})
    endforeach()
    add_library(${target}_header_check OBJECT ${check_sources})
    target_link_libraries(${target}_header_check PRIVATE ${target})
    indoorkit_warnings(${target}_header_check)
    set_target_properties(${target}_header_check PROPERTIES EXCLUDE_FROM_ALL ON)
    if(NOT TARGET header_check)
      add_custom_target(header_check)
    endif()
    add_dependencies(header_check ${target}_header_check)
  endif()
endfunction()

function(indoorkit_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()

# indoorkit_add_test(NAME <name> SOURCES ... [DEPS ...] [LABELS unit|data|slow ...])
function(indoorkit_add_test)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${A_NAME} PRIVATE
    INDOORKIT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    INDOORKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INDOORKIT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    INDOORKIT_CLI_PATH="$<TARGET_FILE:indoorkit>")
  indoorkit_warnings(${A_NAME})
  add_test(NAME ${A_NAME} COMMAND ${A_NAME} --gtest_brief=1)
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  set_tests_properties(${A_NAME} PROPERTIES LABELS "${A_LABELS}" SKIP_RETURN_CODE 77)
endfunction()
