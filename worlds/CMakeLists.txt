add_library(spanbench_worlds
  src/catenary.cpp
  src/conductor_state.cpp
  src/generator.cpp
  src/primitives.cpp
  src/recipe.cpp
  src/sampler.cpp
  src/terrain.cpp
  src/tower_builder.cpp
  src/vegetation.cpp
  src/world.cpp
  src/world_io.cpp
)
add_library(spanbench::worlds ALIAS spanbench_worlds)
target_include_directories(spanbench_worlds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spanbench_worlds PUBLIC spanbench_common Eigen3::Eigen yaml-cpp)
spanbench_configure_target(spanbench_worlds)
