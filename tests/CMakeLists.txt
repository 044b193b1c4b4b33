find_package(GTest REQUIRED)

indoorkit_add_test(NAME navmodel_tests LABELS unit
  SOURCES navmodel/geometry_test.cc navmodel/georef_test.cc navmodel/io_test.cc
          navmodel/validate_test.cc navmodel/evaluate_test.cc navmodel/catalogue_test.cc
  DEPS indoorkit::navmodel)

# Reads the real files in ../shared/data; its tests skip with a reason where they are absent.
indoorkit_add_test(NAME osm_tests LABELS unit data
  SOURCES navmodel/osm_test.cc
  DEPS indoorkit::navmodel)

indoorkit_add_test(NAME export_tests LABELS unit
  SOURCES export/geojson_test.cc
  DEPS indoorkit::export)

indoorkit_add_test(NAME samples_tests LABELS unit
  SOURCES samples/generator_test.cc
  DEPS indoorkit::samples opencv_imgcodecs opencv_core)
target_include_directories(samples_tests PRIVATE ${OpenCV_INCLUDE_DIRS})

indoorkit_add_test(NAME cli_tests LABELS unit
  SOURCES cli/cli_test.cc
  DEPS indoorkit::navmodel nlohmann_json::nlohmann_json)
add_dependencies(cli_tests indoorkit)
