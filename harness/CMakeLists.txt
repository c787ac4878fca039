# The benchmark harness behind `tracs bench` (SPEC §5): protocols, the forked-child runner,
# peer planners, runs.csv and summaries. Kept out of the core library (it forks, execs and
# draws figures through scripts).
add_library(tracs_bench_harness STATIC
  bench_instance.cpp
  child_process.cpp
  csv_writer.cpp
  peer_command.cpp
  plan_check.cpp
  plan_stats.cpp
  planner_run.cpp
  preset_grid.cpp
  protocol_budget.cpp
  protocol_common.cpp
  protocol_fixed_scene.cpp
  protocol_movingai.cpp
  protocol_traffic.cpp
  run_record.cpp
  run_session.cpp
  stress.cpp
  tracs_child.cpp
)
target_include_directories(tracs_bench_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tracs_bench_harness PUBLIC tracs::tracs PRIVATE fmt::fmt tracs_warnings)
