# The library: grid and formats -> routing graph -> routing -> scheduling -> validation/metrics.
add_library(tracs
  aisles.cpp
  atomic_file.cpp
  connectivity_repair.cpp
  cell_search.cpp
  dominator_cuts.cpp
  edge_scheduler.cpp
  goal_avoidance.cpp
  goal_distances.cpp
  graph_builder.cpp
  graph_route_cache.cpp
  grid.cpp
  grid_connectivity.cpp
  grid_search.cpp
  held_in_place.cpp
  hybrid_router.cpp
  input_error.cpp
  instance.cpp
  json_lines.cpp
  junction_table.cpp
  lacam.cpp
  lacam_finish.cpp
  lane_corners.cpp
  lanes.cpp
  lns.cpp
  local_access.cpp
  map_io.cpp
  occupancy_table.cpp
  path_quality.cpp
  peak_memory.cpp
  parking_claims.cpp
  parking_pibt.cpp
  parking_release.cpp
  parking_stall.cpp
  pibt.cpp
  plan_compression.cpp
  plan_improvement.cpp
  plan_polish.cpp
  plan_reordering.cpp
  plan_metrics.cpp
  planner.cpp
  planner_staging.cpp
  unfinished_repair.cpp
  prioritized_planning.cpp
  rough_layout.cpp
  routing_graph.cpp
  scen_io.cpp
  scheduler_admission.cpp
  scheduler_demand.cpp
  scheduler_gate.cpp
  scheduler_recovery.cpp
  scheduler_resolve.cpp
  scheduler_watchdog.cpp
  solution.cpp
  space_time_search.cpp
  staged_replan.cpp
  staging.cpp
  switchable_order.cpp
  tail_shortening.cpp
  solution_io.cpp
  solution_json_io.cpp
  solution_text_io.cpp
  solution_writers.cpp
  termination.cpp
  text_lines.cpp
  validator.cpp
  warehouse_generator.cpp
)
add_library(tracs::tracs ALIAS tracs)
target_include_directories(tracs PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tracs PUBLIC cxx_std_20)
target_link_libraries(tracs
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE fmt::fmt $<BUILD_INTERFACE:tracs_warnings>)
set_target_properties(tracs PROPERTIES POSITION_INDEPENDENT_CODE ON)
