// Shared by the planner tests (test_planner.cpp, test_staging.cpp, the plan reordering and
// improvement tests): a small generated warehouse, instances from tests/data and from
// hand-made plans, and the two checks every plan goes through.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scheduler_test_util.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/planner.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/validator.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs::testutil {

// 4 x 3 shelf blocks with open workstation areas of the given width on both sides.
inline Grid small_warehouse(int workstation = 4) {
  WarehouseLayout l;
  l.block_rows = 4;
  l.block_cols = 3;
  l.workstation_left = workstation;
  l.workstation_right = workstation;
  return generate_warehouse(l);
}

// The instance a hand-made plan implies (each path's first cell its start, its last the goal),
// and the plan as a `stay` solution.
inline Instance instance_of(const std::vector<std::vector<Cell>>& paths) {
  Instance inst;
  for (const auto& p : paths) {
    inst.starts.push_back(p.front());
    inst.goals.push_back(p.back());
  }
  return inst;
}
inline Solution stay_solution(const std::vector<std::vector<Cell>>& paths) {
  Solution s;
  s.variant = Variant::kStay;
  s.paths = paths;
  return s;
}

// A map of tests/data with the first n robots of one of its scens, and its routing graph.
struct DataInstance {
  Instance inst;
  BuiltGraph bg;
};
inline DataInstance data_instance(const std::string& map, const std::string& scen, std::size_t n) {
  const std::string data = TRACS_TEST_DATA;
  const Grid grid = read_map(data + "/" + map);
  return {make_instance(grid, read_scen(data + "/" + scen), n), build_routing_graph(grid)};
}

// warehouse-10-20-10-2-1, random-1, N = 1000, where staging goes first, and its plan with the
// default options (but a long time limit): the instance of the passes after the plan.
struct DenseFleet {
  DataInstance data;
  PlanOptions options;
  PlanResult plain;
};
inline DenseFleet dense_fleet() {
  DenseFleet f{
      data_instance("warehouse-10-20-10-2-1.map", "warehouse-10-20-10-2-1-random-1.scen", 1000), {}, {}};
  f.options.time_limit_s = 300;
  f.plain = solve(f.data.bg, f.data.inst, f.options);
  return f;
}

// The independent validator and the allowed moves of the graph.
inline void expect_valid_plan(const RoutingGraph& g, const Instance& inst, const Solution& plan) {
  const ValidationReport report = validate_solution(g.grid(), inst, plan);
  EXPECT_TRUE(report.valid) << (report.violations.empty() ? "" : report.violations[0].describe());
  const auto errors = check_plan(g, inst, plan);
  EXPECT_TRUE(errors.empty()) << errors.front();
}

// The same for paths that make a `stay` plan of their own instance (instance_of).
inline void expect_valid_stay_paths(const RoutingGraph& g, const std::vector<std::vector<Cell>>& paths) {
  expect_valid_plan(g, instance_of(paths), stay_solution(paths));
}

}  // namespace tracs::testutil
