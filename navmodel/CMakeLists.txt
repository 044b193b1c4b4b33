set(headers
  indoorkit/navmodel/error.h
  indoorkit/navmodel/report.h
  indoorkit/navmodel/geometry.h
  indoorkit/navmodel/georef.h
  indoorkit/navmodel/model.h
  indoorkit/navmodel/io.h
  indoorkit/navmodel/validate.h
  indoorkit/navmodel/osm.h
  indoorkit/navmodel/evaluate.h)
# CGAL (straight skeletons for corridor centre lines) is seen by src/skeleton.cc alone.
find_package(CGAL REQUIRED)
indoorkit_add_library(NAME navmodel
  SOURCES
    src/error.cc src/report.cc src/geometry.cc src/polygon_ops.cc src/georef.cc
    src/model.cc src/io.cc src/validate.cc src/osm.cc src/evaluate.cc src/solid.cc
    src/graph.cc src/skeleton.cc
  HEADERS ${headers}
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS ${GeographicLib_LIBRARIES} nlohmann_json::nlohmann_json LibXml2::LibXml2 Boost::headers CGAL::CGAL)
target_include_directories(indoorkit_navmodel PRIVATE ${GeographicLib_INCLUDE_DIRS})
# Boost.Geometry's rescale policy trips GCC 12's maybe-uninitialized analysis (a false
# positive inside the library); silence it for this one translation unit only.
set_source_files_properties(src/polygon_ops.cc PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
