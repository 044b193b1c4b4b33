add_executable(indoorkit main.cc common.cc simulate.cc info.cc validate.cc eval.cc export.cc plan.cc route.cc)
target_link_libraries(indoorkit PRIVATE indoorkit::navmodel indoorkit::export indoorkit::samples
  indoorkit::plans indoorkit::refine CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(indoorkit PRIVATE INDOORKIT_VERSION="${PROJECT_VERSION}")
indoorkit_warnings(indoorkit)
install(TARGETS indoorkit RUNTIME DESTINATION bin)
