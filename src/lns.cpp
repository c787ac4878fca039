// The large neighbourhood search's searcher (lns.hpp).
#include "lns.hpp"

#include <algorithm>
#include <optional>

namespace tracs::improve_detail {

Lns::Lns(const Grid& grid, const MoveTable& moves, const Instance& inst, const ImproveOptions& options,
         std::int32_t horizon, std::uint64_t seed, std::size_t distance_bytes)
    : Lns(grid, moves, options, horizon, seed, GoalDistances(moves, moves.ids(inst.goals))) {
  dist_.set_memory_bound(distance_bytes);
}

Lns::Lns(const Grid& grid, const MoveTable& moves, const ImproveOptions& options, std::int32_t horizon,
         std::uint64_t seed, GoalDistances dist)
    : grid_(grid),
      moves_(moves),
      options_(options),
      horizon_(horizon),
      rng_(seed),
      occ_(moves.size(), options.variant == Variant::kVanish),
      search_(moves),
      dist_(std::move(dist)) {}

// The lower bounds start as Manhattan distances, each replaced by the distance along the
// allowed moves once that robot's table is made (at once for the tables made before): a BFS
// for every robot up front would cost seconds on the largest presets (20,000 robots, 143k
// cells).
bool Lns::load(const std::vector<std::vector<Cell>>& paths, const Instance& inst, const Termination* stop) {
  const std::size_t n = inst.size();
  if (paths.size() != n) return false;
  paths_.resize(n);
  lb_.resize(n);
  tabu_.assign(n, 0);
  exact_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & 63) == 0 && stop != nullptr && stop->time_up()) return false;
    std::optional<DensePath> p = dense_path(grid_, moves_, paths[i]);
    if (!p || p->back() != moves_.id(inst.goals[i])) return false;
    paths_[i] = std::move(*p);
    lb_[i] = grid_.manhattan(inst.starts[i], inst.goals[i]);
    if (dist_.has_table(i)) {
      lb_[i] = static_cast<std::int32_t>(dist_.get(i, paths_[i].front()));
      exact_[i] = 1;
    }
  }
  occ_.assign(paths_);
  return true;
}

std::int64_t Lns::flowtime() const {
  std::int64_t s = 0;
  for (const auto& p : paths_) s += static_cast<std::int64_t>(p.size()) - 1;
  return s;
}

std::vector<std::vector<Cell>> Lns::paths() const { return cell_paths(moves_, paths_); }

bool Lns::iterate(ImproveReport& report) {
  Choice choice;
  std::vector<std::int32_t> group = choose(choice, nullptr);
  const std::int64_t gain = replan(group, nullptr, choice.shorter_only, true, expansions_for(choice));
  learn(choice, gain, group.size(), last_expanded_);
  if (gain > 0) {
    ++report.accepted_by[choice.rule];
    report.accepted_small_cap += choice.small_cap;
  }
  return gain > 0;
}

std::vector<std::int32_t> Lns::choose(Choice& choice, std::vector<std::uint8_t>* taken) {
  taken_ = taken;
  choice.rule = pick_rule();
  std::vector<std::int32_t> group = neighbourhood(choice.rule);
  if (group.size() < 2) group = random_group();
  choice.shorter_only = rng_.uniform() * (mode_weights_[0] + mode_weights_[1]) < mode_weights_[0];
  choice.small_cap = rng_.uniform() * (cap_weights_[0] + cap_weights_[1]) >= cap_weights_[0];
  if (taken != nullptr) {
    for (std::int32_t r : group) (*taken)[static_cast<std::size_t>(r)] = 1;
  }
  taken_ = nullptr;
  return group;
}

void Lns::learn(const Choice& choice, std::int64_t gain, std::size_t group_size, std::size_t expanded) {
  // Kept above a floor, so that a rule that has not gained for long is still tried.
  const auto follow = [](double& w, double reward) {
    w = std::max(kMinWeight, (1 - kReaction) * w + kReaction * reward);
  };
  follow(weights_[choice.rule], static_cast<double>(gain) / static_cast<double>(group_size));
  // Gain per thousand states: the states are the cost (and, unlike time, the same on any host).
  const double per_state = 1000.0 * static_cast<double>(gain) / static_cast<double>(expanded + 100);
  follow(mode_weights_[choice.shorter_only ? 0 : 1], per_state);
  follow(cap_weights_[choice.small_cap ? 1 : 0], per_state);
}

std::size_t Lns::expansions_for(const Choice& choice) const {
  return choice.small_cap ? std::max<std::size_t>(1, options_.max_expansions * 2 / 5)
                          : options_.max_expansions;
}

void Lns::set_path(std::int32_t r, const DensePath& path) {
  occ_.remove(r, paths_[static_cast<std::size_t>(r)]);
  paths_[static_cast<std::size_t>(r)] = path;
  occ_.add(r, paths_[static_cast<std::size_t>(r)]);
}

bool Lns::try_commit(std::span<const std::int32_t> group, std::span<const DensePath> fresh) {
  std::int64_t old_sum = 0, new_sum = 0;
  for (std::size_t k = 0; k < group.size(); ++k) {
    old_sum += finish(group[k]);
    new_sum += static_cast<std::int64_t>(fresh[k].size()) - 1;
  }
  if (new_sum >= old_sum) return false;
  for (std::int32_t r : group) occ_.remove(r, paths_[static_cast<std::size_t>(r)]);
  std::size_t k = 0;
  for (; k < group.size() && occ_.fits(fresh[k]); ++k) occ_.add(group[k], fresh[k]);
  const bool fit = k == group.size();
  for (std::size_t j = 0; j < group.size(); ++j) {
    if (fit) {
      paths_[static_cast<std::size_t>(group[j])] = fresh[j];
    } else if (j < k) {
      occ_.remove(group[j], fresh[j]);
    }
  }
  if (!fit) {
    for (std::int32_t r : group) occ_.add(r, paths_[static_cast<std::size_t>(r)]);
  }
  return fit;
}

GoalDistances::Lazy Lns::distances(std::int32_t r) {
  const GoalDistances::Lazy d = dist_.lazy(static_cast<std::size_t>(r));
  lb_[r] = static_cast<std::int32_t>(d.at(paths_[r].front()));
  exact_[r] = 1;
  return d;
}

Rule Lns::pick_rule() {
  const double total = weights_[0] + weights_[1] + weights_[2];
  double x = rng_.uniform() * total;
  for (std::size_t r = 0; r < 2; ++r) {
    if (x < weights_[r]) return static_cast<Rule>(r);
    x -= weights_[r];
  }
  return kRandom;
}

std::vector<std::int32_t> Lns::neighbourhood(Rule rule) {
  if (rule == kDelayed) return delayed_group();
  if (rule == kArea) return area_group();
  return random_group();
}

bool Lns::add(std::vector<std::int32_t>& group, std::int32_t r, std::size_t cap) const {
  if (group.size() >= (cap > 0 ? cap : options_.neighborhood)) return false;
  if (!taken(r) && std::find(group.begin(), group.end(), r) == group.end()) group.push_back(r);
  return true;
}

// The most delayed robot not tried lately, and the robots around it (group_around).
std::vector<std::int32_t> Lns::delayed_group() {
  std::int32_t a = -1;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(paths_.size()); ++i) {
    if (tabu_[i] || taken(i) || finish(i) <= lb_[i]) continue;
    if (a < 0 || finish(i) - lb_[i] > finish(a) - lb_[a]) a = i;
  }
  if (a < 0) {  // every robot tried (or none delayed): start over
    std::fill(tabu_.begin(), tabu_.end(), 0);
    return {};
  }
  tabu_[a] = 1;
  return group_around(a);
}

std::vector<std::int32_t> Lns::group_around(std::int32_t a, std::size_t size) {
  const std::size_t cap = size > 0 ? size : options_.neighborhood;
  const auto dist = distances(a);
  std::vector<std::int32_t> group{a};
  const DensePath& pa = paths_[a];
  std::vector<OccupancyTable::Stay> crossing;
  for (const auto& s : occ_.stays(pa.back())) {
    if (s.robot != a && s.last >= lb_[a]) crossing.push_back(s);
  }
  std::sort(crossing.begin(), crossing.end(), [](const auto& x, const auto& y) { return x.last > y.last; });
  for (const auto& s : crossing) {
    if (group.size() * 2 > cap) break;
    add(group, s.robot, cap);
  }
  std::int32_t v = pa.front();
  for (std::int32_t t = 0; group.size() < cap; ++t) {
    const std::int32_t o = occ_.occupant(v, t);
    if (o >= 0 && o != a) add(group, o, cap);
    if (dist.at(v) == 0) break;
    std::int32_t next = -1, ties = 0;
    for (std::int32_t w : moves_.out(v)) {  // a shortest next cell, ties at random
      if (dist.at(w) + 1 != dist[v]) continue;
      if (rng_.below(static_cast<std::uint64_t>(++ties)) == 0) next = w;
    }
    v = next;
  }
  for (const auto& s : crossing) add(group, s.robot, cap);
  return group;
}

// Robots near one place and time: a random robot's cell at a random step, and the cells
// around it (breadth first), taking whoever stands there within a few steps of that time.
std::vector<std::int32_t> Lns::area_group() {
  const auto r = static_cast<std::int32_t>(rng_.below(paths_.size()));
  const DensePath& p = paths_[r];
  const auto t0 = static_cast<std::int32_t>(rng_.below(p.size()));
  if (taken(r)) return {};
  constexpr std::int32_t kWindow = 8;
  std::vector<std::int32_t> group{r}, cells{p[static_cast<std::size_t>(t0)]};
  std::vector<std::uint8_t>& mark = mark_;  // all 0 between calls
  mark.resize(static_cast<std::size_t>(moves_.size()), 0);
  mark[static_cast<std::size_t>(cells[0])] = 1;
  for (std::size_t h = 0; h < cells.size() && h < 256 && group.size() < options_.neighborhood; ++h) {
    for (const auto& s : occ_.stays(cells[h])) {
      if (s.first <= t0 + kWindow && s.last >= t0 - kWindow) add(group, s.robot);
    }
    for (auto span : {moves_.out(cells[h]), moves_.in(cells[h])}) {
      for (std::int32_t w : span) {
        if (!mark[static_cast<std::size_t>(w)]) {
          mark[static_cast<std::size_t>(w)] = 1;
          cells.push_back(w);
        }
      }
    }
  }
  for (std::int32_t c : cells) mark[static_cast<std::size_t>(c)] = 0;
  return group;
}

std::vector<std::int32_t> Lns::random_group() {
  std::vector<std::int32_t> group;
  const std::size_t n = paths_.size();
  for (std::size_t tries = 0; group.size() < std::min(n, options_.neighborhood) && tries < 8 * n + 64;
       ++tries) {
    add(group, static_cast<std::int32_t>(rng_.below(n)));
  }
  return group;
}

// A robot whose search fails keeps its old path when that still fits among the new ones, so
// one hard robot does not waste the rest.
std::int64_t Lns::replan(std::vector<std::int32_t>& group, std::vector<DensePath>* old, bool shorter_only,
                         bool shuffle, std::size_t max_expansions) {
  if (max_expansions == 0) max_expansions = options_.max_expansions;
  std::int64_t old_sum = 0, lb_left = 0;
  last_expanded_ = 0;
  for (std::int32_t r : group) {
    if (!exact_[r]) distances(r);  // the exact bound, for the room below (once: it never changes)
    old_sum += finish(r);
    lb_left += lb_[r];
    occ_.remove(r, paths_[r]);
  }
  if (shuffle) rng_.shuffle(group);
  if (old != nullptr) {
    old->clear();
    for (std::int32_t r : group) old->push_back(paths_[r]);
  }
  fresh_.assign(group.size(), {});
  std::int64_t new_sum = 0;
  std::size_t done = 0;
  for (; done < group.size(); ++done) {
    const std::int32_t r = group[done];
    lb_left -= lb_[r];
    // The sum must end below old_sum, and every robot after this one needs its bound.
    const std::int64_t room = old_sum - 1 - new_sum - lb_left;
    const auto horizon = static_cast<std::int32_t>(std::min<std::int64_t>(room, horizon_));
    bool found = false;
    // Shorter-only mode (Choice): while the old path still fits, only a shorter one counts.
    // In the free mode whether it fits matters only when the search fails.
    const bool old_fits = shorter_only && occ_.fits(paths_[r]);
    const std::int32_t bound = old_fits ? std::min(horizon, finish(r) - 1) : horizon;
    if (bound >= lb_[r]) {
      const SearchLimits limits{
          .horizon = bound, .max_expansions = max_expansions, .vanish = options_.variant == Variant::kVanish};
      found = search_.plan(occ_, distances(r), paths_[r].front(), paths_[r].back(), limits, fresh_[done]);
      last_expanded_ += search_.expanded();
    }
    if (!found && (old_fits || (!shorter_only && occ_.fits(paths_[r])))) {
      fresh_[done] = paths_[r];
      found = true;
    }
    if (!found) break;
    occ_.add(r, fresh_[done]);
    new_sum += static_cast<std::int64_t>(fresh_[done].size()) - 1;
  }
  const bool keep = done == group.size() && new_sum < old_sum;
  if (keep) {  // the table holds the new paths already
    for (std::size_t k = 0; k < group.size(); ++k) paths_[group[k]] = std::move(fresh_[k]);
    return old_sum - new_sum;
  }
  for (std::size_t k = 0; k < done; ++k) occ_.remove(group[k], fresh_[k]);
  for (std::int32_t r : group) occ_.add(r, paths_[r]);
  return 0;
}

}  // namespace tracs::improve_detail
