# indoorkit::export — standard formats written from the model (and GeoJSON read back).
indoorkit_add_library(NAME export
  SOURCES src/geojson.cc src/export.cc
  HEADERS indoorkit/export/geojson.h indoorkit/export/export.h
  PUBLIC_DEPS indoorkit::navmodel
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
