// Plans two robots through a tiny hand-made warehouse with the installed library and checks
// the plan with the library's validator: exit 0 only when both agree it is solved and valid.
#include <cstdio>
#include <sstream>
#include <string>

#include "tracs/graph_builder.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/planner.hpp"

int main() {
  std::istringstream map("type octile\nheight 3\nwidth 10\nmap\n..........\n.TTTT.TTT.\n..........\n");
  const tracs::Grid grid = tracs::parse_map(map, "tiny.map");
  const tracs::BuiltGraph graph = tracs::build_routing_graph(grid);
  const tracs::Instance inst = tracs::random_instance(grid, 2, 1);
  tracs::PlanOptions options;
  options.variant = tracs::Variant::kStay;
  const tracs::PlanResult result = tracs::solve(graph, inst, options);
  std::printf("%s valid=%d\n", std::string(tracs::to_string(result.status)).c_str(),
              result.metrics.validated);
  return result.status == tracs::PlanStatus::kSolved && result.metrics.validated ? 0 : 1;
}
