find_package(GTest REQUIRED)

indoorkit_add_test(NAME navmodel_tests LABELS unit
  SOURCES navmodel/geometry_test.cc navmodel/georef_test.cc navmodel/io_test.cc
          navmodel/validate_test.cc navmodel/evaluate_test.cc navmodel/catalogue_test.cc
          navmodel/solid_test.cc
  DEPS indoorkit::navmodel nlohmann_json::nlohmann_json)

# Reads the real files in ../shared/data; its tests skip with a reason where they are absent.
indoorkit_add_test(NAME osm_tests LABELS unit data
  SOURCES navmodel/osm_test.cc
  DEPS indoorkit::navmodel)

indoorkit_add_test(NAME export_tests LABELS unit
  SOURCES export/geojson_test.cc export/formats_test.cc
  DEPS indoorkit::export indoorkit::samples indoorkit::plans LibXml2::LibXml2 nlohmann_json::nlohmann_json)

# Routing scenarios and agreement with networkx and pgRouting (a throw-away PostgreSQL
# server on loopback, tests/routing/pg_harness.sh).
indoorkit_add_test(NAME routing_tests LABELS unit
  SOURCES routing/routing_test.cc
  DEPS indoorkit::navmodel indoorkit::export indoorkit::samples indoorkit::plans)

indoorkit_add_test(NAME samples_tests LABELS unit
  SOURCES samples/generator_test.cc
  DEPS indoorkit::samples opencv_imgcodecs opencv_imgproc opencv_core)
target_include_directories(samples_tests PRIVATE ${OpenCV_INCLUDE_DIRS})

indoorkit_add_test(NAME cli_tests LABELS unit
  SOURCES cli/cli_test.cc
  DEPS indoorkit::navmodel nlohmann_json::nlohmann_json)
add_dependencies(cli_tests indoorkit)

indoorkit_add_test(NAME plans_tests LABELS unit
  SOURCES plans/plan_test.cc
  DEPS indoorkit::plans indoorkit::samples opencv_imgcodecs opencv_imgproc opencv_core nlohmann_json::nlohmann_json)
target_include_directories(plans_tests PRIVATE ${OpenCV_INCLUDE_DIRS})

# The real files in ../shared/data: exits 77 (ctest: Skipped) where they are absent.
add_executable(realdata_tests realdata/realdata_main.cc realdata/osm_real_test.cc realdata/plan_real_test.cc)
target_link_libraries(realdata_tests PRIVATE indoorkit::navmodel indoorkit::plans opencv_imgcodecs opencv_imgproc opencv_core GTest::gtest)
target_include_directories(realdata_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(realdata_tests PRIVATE
  INDOORKIT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" INDOORKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INDOORKIT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
indoorkit_warnings(realdata_tests)
add_test(NAME realdata_tests COMMAND realdata_tests)
set_tests_properties(realdata_tests PROPERTIES LABELS "data" SKIP_RETURN_CODE 77)

# Benchmarks: built, never run by ctest (speed is measured, not asserted).
if(INDOORKIT_BUILD_BENCHMARKS)
  add_executable(plan_bench bench/plan_bench.cc)
  target_link_libraries(plan_bench PRIVATE indoorkit::plans indoorkit::samples nlohmann_json::nlohmann_json)
  indoorkit_warnings(plan_bench)
  add_executable(export_bench bench/export_bench.cc)
  target_link_libraries(export_bench PRIVATE indoorkit::export indoorkit::samples nlohmann_json::nlohmann_json)
  indoorkit_warnings(export_bench)
  add_executable(routing_bench bench/routing_bench.cc)
  target_link_libraries(routing_bench PRIVATE indoorkit::export indoorkit::samples nlohmann_json::nlohmann_json)
  target_compile_definitions(routing_bench PRIVATE INDOORKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  indoorkit_warnings(routing_bench)
endif()

# docs/ pictures of exports as a real glTF importer (assimp) reads them, drawn offscreen by
# OSMesa; built when both are installed (scripts/make-doc-images.sh runs it).
find_package(assimp QUIET)
find_library(OSMESA_LIBRARY OSMesa)
find_library(GLU_LIBRARY GLU)
add_executable(draw_routes tools/draw_routes.cc)
target_link_libraries(draw_routes PRIVATE indoorkit::navmodel nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc opencv_core)
target_include_directories(draw_routes PRIVATE ${OpenCV_INCLUDE_DIRS})
if(assimp_FOUND AND OSMESA_LIBRARY AND GLU_LIBRARY)
  add_executable(render_glb tools/render_glb.cc)
  target_link_libraries(render_glb PRIVATE assimp::assimp ${OSMESA_LIBRARY} ${GLU_LIBRARY} opencv_imgcodecs opencv_imgproc opencv_core)
  target_include_directories(render_glb PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
