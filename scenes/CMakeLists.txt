# etasim::scenes — scenario files, materials, procedural and glTF geometry, moving actors.
# The bottom layer: it depends on no other etasim library.

set(ETASIM_DEFAULT_SCENARIO "${ETASIM_ASSET_DIR}/scenarios/default.yaml")
file(READ "${ETASIM_DEFAULT_SCENARIO}" ETASIM_DEFAULT_SCENARIO_YAML)
configure_file(default_scenario.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/scenes/default_scenario.h" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ETASIM_DEFAULT_SCENARIO}")

add_library(etasim_scenes STATIC
  asset_paths.cpp
  corridor.cpp
  floor_profile.cpp
  gltf_io.cpp
  input_error.cpp
  isa_path.cpp
  material.cpp
  mesh.cpp
  obstacle_kinds.cpp
  person.cpp
  scenario_loader.cpp
  scene.cpp
  semantic_class.cpp
  sha256.cpp
  swinging_door.cpp
  yaml_reader.cpp
)
add_library(etasim::scenes ALIAS etasim_scenes)
target_include_directories(etasim_scenes PUBLIC
  "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_compile_definitions(etasim_scenes PRIVATE ETASIM_ASSET_DIR="${ETASIM_ASSET_DIR}")
target_link_libraries(etasim_scenes
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json  # option_table.h writes JSON
  PRIVATE etasim::warnings TinyGLTF::TinyGLTF glm::glm)
