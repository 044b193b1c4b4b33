# indoorkit::plans — evacuation-plan photo to FloorPlan (issue 3). Until its stages land the
# target is an interface onto navmodel, so dependents can already link it.
add_library(indoorkit_plans INTERFACE)
add_library(indoorkit::plans ALIAS indoorkit_plans)
target_link_libraries(indoorkit_plans INTERFACE indoorkit::navmodel)
