# io: scene XML (Teuchos ParameterList) reading, includes, overrides, validation; the CLI.
add_library(plunge_io ParameterTools.cpp)
target_include_directories(plunge_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plunge_io PUBLIC plunge_trilinos)

# The scene schema composes every module's valid parameters, so it sits above solvers/.
add_library(plunge_scene Scene.cpp)
target_link_libraries(plunge_scene PUBLIC plunge_solvers plunge_io)
target_compile_definitions(plunge_scene PRIVATE
  PLUNGE_PARAMETER_LISTS_DIR="${PROJECT_SOURCE_DIR}/parameter-lists")
