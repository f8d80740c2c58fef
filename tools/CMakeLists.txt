# Developer tools; not installed. make_heightmap regenerates the bundled worlds' heightmaps:
#   cmake --build build --target vde_heightmaps
add_executable(make_heightmap make_heightmap.cpp)
# It uses libvde's private PNG writer, so it sees src/ like the tests do.
target_include_directories(make_heightmap PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(make_heightmap PRIVATE vde)
vde_warnings(make_heightmap)

add_custom_target(vde_heightmaps
  COMMAND make_heightmap hills ${PROJECT_SOURCE_DIR}/worlds/hills.png
  COMMAND make_heightmap bumpy ${PROJECT_SOURCE_DIR}/worlds/bumpy.png
  DEPENDS make_heightmap
  COMMENT "Regenerating worlds/hills.png and worlds/bumpy.png"
  VERBATIM)

# make_car_meshes writes the bundled vehicles' OBJ + MTL meshes (vehicles/meshes/) from the
# vehicle files' dimensions, through the public API only; given the folder, it takes every
# vehicles/*.toml, so a new vehicle file needs no change here:
#   cmake --build build --target vde_car_meshes
add_executable(make_car_meshes make_car_meshes.cpp car_meshes/body_style.cpp car_meshes/body_mesh.cpp
                               car_meshes/wheel_mesh.cpp)
target_link_libraries(make_car_meshes PRIVATE vde)
vde_warnings(make_car_meshes)

add_custom_target(vde_car_meshes
  COMMAND make_car_meshes ${PROJECT_SOURCE_DIR}/vehicles
  DEPENDS make_car_meshes
  COMMENT "Regenerating vehicles/meshes/*.obj and *.mtl"
  VERBATIM)

# steering_feel_plot writes docs/input.md's plot of the steering-wheel torque against lateral
# acceleration for every vehicles/*.toml (and prints the table beside it); it uses libvde's
# SVG writer (src/compare, in vde_bench):
#   cmake --build build --target vde_steering_feel_plot
add_executable(steering_feel_plot steering_feel_plot.cpp)
target_include_directories(steering_feel_plot PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(steering_feel_plot PRIVATE vde_bench vde)
vde_warnings(steering_feel_plot)

file(GLOB VDE_SHIPPED_VEHICLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/vehicles/*.toml)
add_custom_target(vde_steering_feel_plot
  COMMAND steering_feel_plot ${PROJECT_SOURCE_DIR}/docs/img/steering_torque_vs_ay.svg ${VDE_SHIPPED_VEHICLES}
  DEPENDS steering_feel_plot
  COMMENT "Regenerating docs/img/steering_torque_vs_ay.svg (the table goes to stdout)"
  VERBATIM)
