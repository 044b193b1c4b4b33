# indoorkit::samples — the world generator (truth, plan sheets, photos, OSM neighbourhoods).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs freetype)
indoorkit_add_library(NAME samples
  SOURCES src/layout.cc src/sheet.cc src/photo.cc src/generator.cc src/grid.cc
  HEADERS indoorkit/samples/generator.h indoorkit/samples/grid.h
  PUBLIC_DEPS indoorkit::navmodel
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_freetype nlohmann_json::nlohmann_json)
target_include_directories(indoorkit_samples PRIVATE ${OpenCV_INCLUDE_DIRS})
