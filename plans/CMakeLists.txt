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
# Tesseract's LSTM runs its gates in OpenMP sections; an engine per thread is faster with a
# team of one (text_reader.cc sets it: OMP_THREAD_LIMIT is read only at program start).
find_package(OpenMP REQUIRED COMPONENTS CXX)
set_source_files_properties(src/text_reader.cc PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(indoorkit_plans PRIVATE ${OpenMP_CXX_LIBRARIES})
