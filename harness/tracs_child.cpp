#include "tracs_child.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace tracs::harness {

std::map<std::string, std::string> tracs_param_columns(const TracsParams& p) {
  return {{"threads", std::to_string(p.threads)}};
}

// TEMPORARY until the planner (scheduler branch) is merged.
std::string tracs_child_main(const Grid&, const Instance&, Variant, const TracsParams&, double,
                             const std::filesystem::path&) {
  throw std::runtime_error("the TRACS planner is not merged yet; use --no-tracs");
}

TracsChildReport parse_tracs_child_output(const std::string& json) {
  TracsChildReport r;
  try {
    const auto j = nlohmann::json::parse(json);
    r.status = j.value("status", "");
    r.message = j.value("message", "");
    r.planning_ms = j.value("planning_ms", 0.0);
    r.graph_ms = j.value("graph_ms", 0.0);
    r.contention_events = j.value("contention_events", std::int64_t{-1});
  } catch (const nlohmann::json::exception& e) {
    r.status = "error";
    r.message = std::string("garbled report from the planner child: ") + e.what();
  }
  return r;
}

}  // namespace tracs::harness
