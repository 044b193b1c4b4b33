# indoorkit::plans — evacuation-plan photo to a georeferenced coarse model (issue 3).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ximgproc)
indoorkit_add_library(NAME plans
  SOURCES src/sheet.cc src/floorplan.cc src/match.cc src/text_reader.cc src/ocr.cc src/scalebar.cc src/north.cc src/pipeline.cc
  HEADERS indoorkit/plans/plan.h
  PUBLIC_DEPS indoorkit::navmodel
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_ximgproc nlohmann_json::nlohmann_json)
target_include_directories(indoorkit_plans PRIVATE ${OpenCV_INCLUDE_DIRS})
pkg_check_modules(TESSERACT REQUIRED IMPORTED_TARGET tesseract lept)
target_link_libraries(indoorkit_plans PRIVATE PkgConfig::TESSERACT)
# Room labels are read by two engines side by side (plans/src/ocr.cc).
find_package(Threads REQUIRED)
target_link_libraries(indoorkit_plans PRIVATE Threads::Threads)
