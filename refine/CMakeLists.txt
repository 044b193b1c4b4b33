# indoorkit::refine — foot-IMU traces, OCR, scans (later issues). Interface onto navmodel
# until its first stage lands.
add_library(indoorkit_refine INTERFACE)
add_library(indoorkit::refine ALIAS indoorkit_refine)
target_link_libraries(indoorkit_refine INTERFACE indoorkit::navmodel)
