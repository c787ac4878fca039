// `tracs bench fixed-scene | budget | traffic | movingai`: option parsing only; the protocols
// live in harness/ (protocols.hpp).
#include <fmt/format.h>

#include <fstream>
#include <functional>
#include <memory>

#include "cli_common.hpp"
#include "harness/protocols.hpp"
#include "plot_runner.hpp"

namespace tracs::cli {

namespace {

using harness::CommonOptions;
using harness::MapChoice;

struct CommonArgs {
  std::string out;
  std::vector<std::string> peers;
  bool no_tracs = false;
  bool keep_plans = false;
  bool no_figures = false;
  int threads = 0;  // 0: the planner's default
  double rho = tracs::PlanOptions{}.rho;
  int headway = tracs::PlanOptions{}.headway;
  int k = tracs::PlanOptions{}.router.k;
  int radius = tracs::PlanOptions{}.router.radius;
  bool reorder = false;
  double improve_s = 0;  // 0: no improvement phase
  std::size_t improve_threads = 1;
};

// The command line as typed, for summary.md ("the exact command line that produced it").
std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string line;
  std::size_t i = 0;
  bool first = true;
  while (i < all.size()) {
    std::size_t end = all.find('\0', i);
    if (end == std::string::npos) end = all.size();
    std::string arg = all.substr(i, end - i);
    if (first) {
      arg = "tracs";  // the build path says nothing to a reader
      first = false;
    }
    if (arg.find_first_of(" '\"{}$*?") != std::string::npos) {
      std::string q = "'";
      for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      arg = q + "'";
    }
    line += (line.empty() ? "" : " ") + arg;
    i = end + 1;
  }
  return line;
}

void add_common(CLI::App* cmd, CommonArgs& a, double& time_limit, double default_limit,
                const char* limit_name) {
  cmd->add_option("--out", a.out, "Output folder (runs.csv, summary.md, figures)")->required();
  cmd->add_option("--peer", a.peers,
                  "Another planner: NAME='COMMAND' with {map} {scen} {n} {seed} {time_limit} "
                  "{out}; repeatable")
      ->allow_extra_args(false);
  cmd->add_flag("--no-tracs", a.no_tracs, "Run only the peers");
  cmd->add_flag("--keep-plans", a.keep_plans, "Keep every plan file under DIR/plans");
  cmd->add_flag("--no-figures", a.no_figures, "Skip the matplotlib figures");
  cmd->add_option("--threads", a.threads, "TRACS routing threads (0: planner default)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rho", a.rho, "TRACS edge occupancy ratio rho, C(e)=max(1,floor(rho*len))")
      ->check(finite_number())
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd->add_option("--headway", a.headway, "TRACS headway Delta (steps)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--k", a.k, "TRACS entry/exit candidates per robot")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--radius", a.radius, "TRACS local search radius")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--reorder", a.reorder, "TRACS: the stay reordering pass at the end (tracs plan --reorder)");
  cmd->add_option(
         "--improve", a.improve_s,
         "TRACS: improve each stay plan for SEC seconds within the run's limit (tracs plan --improve)")
      ->check(finite_number())
      ->check(CLI::Range(1e-6, 1e9));
  cmd->add_option("--improve-threads", a.improve_threads,
                  "TRACS: searchers of --improve replanning at once (tracs plan --improve-threads)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{64}))
      ->capture_default_str();
  time_limit = default_limit;
  cmd->add_option(limit_name, time_limit, "Per-run time limit, seconds")
      ->check(finite_number())
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

CommonOptions common_options(const CommonArgs& a, double time_limit) {
  CommonOptions o;
  o.out_dir = a.out;
  for (const auto& p : a.peers) o.peers.push_back(harness::parse_peer(p));
  o.run_tracs = !a.no_tracs;
  o.keep_plans = a.keep_plans;
  o.time_limit_s = time_limit;
  if (a.threads > 0) o.tracs.options.router.threads = a.threads;
  o.tracs.options.rho = a.rho;
  o.tracs.options.headway = a.headway;
  o.tracs.options.router.k = a.k;
  o.tracs.options.router.radius = a.radius;
  o.tracs.options.reorder = a.reorder;
  o.tracs.options.improve = a.improve_s > 0;
  if (o.tracs.options.improve) o.tracs.options.improvement.time_s = a.improve_s;
  o.tracs.options.improvement.threads = a.improve_threads;
  o.command_line = own_command_line();
  if (!a.no_figures) o.draw = run_plot_script;
  if (!o.run_tracs && o.peers.empty()) {
    throw std::invalid_argument("--no-tracs leaves nothing to run: add a --peer");
  }
  return o;
}

void add_map_choice(CLI::App* cmd, MapChoice& m, std::string& map_file) {
  auto* preset = cmd->add_option("--preset", m.preset, "Generated warehouse preset")
                     ->check(CLI::IsMember({"81x125", "207x457", "307x927"}))
                     ->capture_default_str();
  cmd->add_option("--map", map_file, "A .map file instead of a preset")
      ->check(CLI::ExistingFile)
      ->excludes(preset);
}

std::vector<Variant> variants_of(const std::string& v) {
  if (v == "both") return {Variant::kStay, Variant::kVanish};
  return {*parse_variant(v)};
}

// What the protocol subcommands share: --out and the TRACS/peer options, a per-run limit,
// optionally --preset/--map and --variant. `own` adds the protocol's options; `start` runs it
// once the common options are filled in (variant: the --variant text, "" without one).
struct ProtocolSpec {
  const char* name;
  const char* description;
  double default_limit;
  const char* limit_name;
  bool map_choice = true;
  std::vector<std::string> variants;  // allowed --variant values (first: default); none: no option
};

template <class Options>
void add_protocol(CLI::App& bench, Runner& run, const ProtocolSpec& spec,
                  const std::function<void(CLI::App*, Options&)>& own,
                  const std::function<int(Options&, const std::string&)>& start) {
  auto o = std::make_shared<Options>();
  auto a = std::make_shared<CommonArgs>();
  auto limit = std::make_shared<double>();
  auto map_file = std::make_shared<std::string>();
  auto variant = std::make_shared<std::string>(spec.variants.empty() ? "" : spec.variants.front());
  CLI::App* cmd = bench.add_subcommand(spec.name, spec.description);
  add_common(cmd, *a, *limit, spec.default_limit, spec.limit_name);
  if constexpr (requires { o->map; }) {
    if (spec.map_choice) add_map_choice(cmd, o->map, *map_file);
  }
  own(cmd, *o);
  if (!spec.variants.empty()) {
    cmd->add_option("--variant", *variant, "At-goal variant")
        ->check(CLI::IsMember(spec.variants))
        ->capture_default_str();
  }
  cmd->callback([&run, o, a, limit, map_file, variant, start] {
    run = [o, a, limit, map_file, variant, start] {
      o->common = common_options(*a, *limit);
      if constexpr (requires { o->map; }) {
        if (!map_file->empty()) o->map.map_file = *map_file;
      }
      return start(*o, *variant);
    };
  });
}

}  // namespace

void add_bench_protocol_commands(CLI::App& bench, Runner& run) {
  using harness::BudgetOptions;
  using harness::FixedSceneOptions;
  using harness::MovingaiOptions;
  using harness::TrafficOptions;
  add_protocol<FixedSceneOptions>(
      bench, run,
      {"fixed-scene",
       "One warehouse, N = 100..1000, several seeds (paper Table I, Fig. 3)",
       600.0,
       "--time-limit",
       true,
       {"stay", "vanish", "both"}},
      [](CLI::App* cmd, FixedSceneOptions& o) {
        cmd->add_option("--n", o.ns, "Fleet sizes, comma separated (default 100,200,...,1000)")
            ->delimiter(',')
            ->check(CLI::PositiveNumber);
        cmd->add_option("--seeds", o.seeds, "Seeds 1..K per N")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
      },
      [](FixedSceneOptions& o, const std::string& variant) {
        if (o.ns.empty()) {
          for (std::size_t n = 100; n <= 1000; n += 100) o.ns.push_back(n);
        }
        o.variants = variants_of(variant);
        return harness::run_fixed_scene(o);
      });
  add_protocol<BudgetOptions>(
      bench, run,
      {"budget",
       "Double N from --start until a run fails or exceeds the budget (Table II)",
       600.0,
       "--budget",
       true,
       {"stay", "vanish"}},
      [](CLI::App* cmd, BudgetOptions& o) {
        cmd->add_option("--start", o.start, "First fleet size")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        cmd->add_option("--max-n", o.max_n, "Stop doubling above this N (0: no cap)")->capture_default_str();
        cmd->add_option("--seed", o.seed, "Instance seed")->check(unsigned_integer())->capture_default_str();
      },
      [](BudgetOptions& o, const std::string& variant) {
        o.variant = *parse_variant(variant);
        return harness::run_budget(o);
      });
  add_protocol<TrafficOptions>(
      bench, run,
      {"traffic",
       "Occupancy and contention heatmaps for one instance (paper Fig. 5)",
       600.0,
       "--time-limit",
       true,
       {"stay", "vanish"}},
      [](CLI::App* cmd, TrafficOptions& o) {
        cmd->add_option("--n", o.n, "Fleet size")->check(CLI::PositiveNumber)->capture_default_str();
        cmd->add_option("--seed", o.seed, "Instance seed")->check(unsigned_integer())->capture_default_str();
      },
      [](TrafficOptions& o, const std::string& variant) {
        o.variant = *parse_variant(variant);
        return harness::run_traffic(o);
      });
  auto scens = std::make_shared<std::vector<std::string>>();
  auto movingai_map = std::make_shared<std::string>();
  add_protocol<MovingaiOptions>(
      bench, run, {"movingai", "MovingAI map and scens, first N rows, stay", 60.0, "--time-limit", false, {}},
      [scens, movingai_map](CLI::App* cmd, MovingaiOptions& o) {
        cmd->add_option("--map", *movingai_map, "MovingAI .map")->required()->check(CLI::ExistingFile);
        cmd->add_option("--scens", *scens, "Scen files, comma separated")
            ->required()
            ->delimiter(',')
            ->check(CLI::ExistingFile);
        cmd->add_option("--n", o.ns, "Fleet sizes, comma separated")
            ->required()
            ->delimiter(',')
            ->check(CLI::PositiveNumber);
      },
      [scens, movingai_map](MovingaiOptions& o, const std::string&) {
        o.map_file = *movingai_map;
        o.scens.assign(scens->begin(), scens->end());
        return harness::run_movingai(o);
      });
}

}  // namespace tracs::cli
