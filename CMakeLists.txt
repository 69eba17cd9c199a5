cmake_minimum_required(VERSION 3.16)
project(relay_planner)

# ROS 2 Jazzy package: the relay_planner interfaces (msg/) generated with rosidl, plus the
# Rust node (built by cargo, installed as lib/relay_planner/relay_planner_node).
#
# Builds with a system ROS 2 (colcon build) and with the PyPI ros-jazzy-* wheels
# (scripts/setup_ros_venv.sh, which passes -DRELAY_PLANNER_BUILD_RUST=OFF).

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/SlotSetpoint.msg"
  "msg/RelayPlan.msg"
  DEPENDENCIES std_msgs geometry_msgs builtin_interfaces
)
ament_export_dependencies(rosidl_default_runtime)

# --- The Rust node --------------------------------------------------------------------------
option(RELAY_PLANNER_BUILD_RUST
  "Run 'cargo build --release' as part of the build, into the build directory" ON)
# cargo's target directory is colcon's build directory, not the source tree.
set(RELAY_PLANNER_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo")
if(RELAY_PLANNER_BUILD_RUST)
  set(_relay_planner_default_binary "${RELAY_PLANNER_CARGO_TARGET_DIR}/release/relay_planner")
else()
  set(_relay_planner_default_binary "${CMAKE_CURRENT_SOURCE_DIR}/target/release/relay_planner")
endif()
set(RELAY_PLANNER_NODE_BINARY "${_relay_planner_default_binary}"
  CACHE FILEPATH "The relay_planner executable to install as lib/relay_planner/relay_planner_node")

if(RELAY_PLANNER_BUILD_RUST)
  find_program(CARGO_EXECUTABLE cargo)
  if(CARGO_EXECUTABLE)
    # cargo is incremental: a no-op when the binary is up to date. The installed node has no
    # debug information (the developers' release profile keeps it for profiling).
    add_custom_target(relay_planner_cargo ALL
      COMMAND "${CMAKE_COMMAND}" -E env CARGO_PROFILE_RELEASE_DEBUG=0
        CARGO_PROFILE_RELEASE_STRIP=debuginfo
        "${CARGO_EXECUTABLE}" build --release --locked --bin relay_planner
        --target-dir "${RELAY_PLANNER_CARGO_TARGET_DIR}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
      COMMENT "cargo build --release (relay_planner node)"
      USES_TERMINAL
      VERBATIM)
  elseif(NOT EXISTS "${RELAY_PLANNER_NODE_BINARY}")
    message(WARNING "relay_planner: cargo not found and ${RELAY_PLANNER_NODE_BINARY} "
      "does not exist: the node will not be installed (interfaces only)")
  endif()
endif()

# Checked at install time, so that an interfaces-only build (binary not built yet) still
# installs; file(INSTALL) honours DESTDIR and 'cmake --install --prefix'.
install(CODE "
  if(EXISTS \"${RELAY_PLANNER_NODE_BINARY}\")
    file(INSTALL
      DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/${PROJECT_NAME}\"
      TYPE PROGRAM
      RENAME relay_planner_node
      FILES \"${RELAY_PLANNER_NODE_BINARY}\")
  else()
    message(STATUS \"relay_planner: ${RELAY_PLANNER_NODE_BINARY} not found: node not installed\")
  endif()
")

# Parameter files and launch scripts; OPTIONAL: a missing directory is skipped at install time.
install(DIRECTORY config launch_scripts
  DESTINATION share/${PROJECT_NAME}
  OPTIONAL)

ament_package()
