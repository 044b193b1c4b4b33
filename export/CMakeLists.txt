# indoorkit::export — standard formats written from the model (and read back for checks).
# CGAL (triangulation of faces for the meshes) is used by src/mesh.cc alone and links
# privately: no CGAL header reaches any other translation unit.
find_package(CGAL REQUIRED)
indoorkit_add_library(NAME export
  SOURCES src/geojson.cc src/export.cc src/xml_writer.cc src/shapes.cc src/gml_common.cc
          src/citygml.cc src/cityjson.cc src/indoorgml.cc src/osm_indoor.cc src/mesh.cc src/readback.cc src/graph_formats.cc
  HEADERS indoorkit/export/geojson.h indoorkit/export/export.h indoorkit/export/readback.h
  PUBLIC_DEPS indoorkit::navmodel
  PRIVATE_DEPS nlohmann_json::nlohmann_json LibXml2::LibXml2 CGAL::CGAL)
