#include "scheduler_watchdog.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tracs::sched {

Watchdog::Watchdog(const State& s) {
  const std::int64_t rules = s.opt.waiver_wait + std::max(0, s.opt.headway);
  stall_bound_ = s.opt.stall_steps > 0 ? s.opt.stall_steps : std::max<std::int64_t>(64, 4 * rules + 32);
  const std::int64_t side = s.grid.width() + s.grid.height();
  livelock_bound_ = s.opt.livelock_steps > 0 ? s.opt.livelock_steps : 8 * side + 512;
}

void Watchdog::observe(const State& s, bool moved) {
  if (moved) last_move_ = s.t;
  if (s.finished > best_finished_) {
    best_finished_ = s.finished;
    last_finish_ = s.t;
  }
}

std::optional<std::string> Watchdog::check(const State& s) const {
  const auto n = static_cast<std::int32_t>(s.robots.size());
  if (s.t - last_move_ > stall_bound_) {
    return fmt::format("deadlock: no robot moved since step {} ({} of {} robots unfinished): {}", last_move_,
                       n - s.finished, n, describe_unfinished(s, 8));
  }
  if (s.t - last_finish_ > livelock_bound_) {
    return fmt::format("livelock: no robot finished since step {} ({} of {} robots unfinished): {}",
                       last_finish_, n - s.finished, n, describe_unfinished(s, 8));
  }
  return std::nullopt;
}

std::string describe_unfinished(const State& s, int limit) {
  std::string out;
  int listed = 0;
  int total = 0;
  const Grid& g = s.grid;
  auto at = [&g](Cell c) { return cell_text(g, c); };
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const Robot& r = s.robots[i];
    if (r.phase != Phase::kMoving) continue;
    ++total;
    if (listed >= limit) continue;
    ++listed;
    if (!out.empty()) out += "; ";
    out += fmt::format("robot {} at {} (goal {})", i, at(r.cell), at(r.goal));
    if (static_cast<std::size_t>(r.pos) + 1 < r.route.size()) {
      const Cell next = r.route[r.pos + 1];
      out += fmt::format(" waits {} steps for {}", r.wait, at(next));
      if (r.reroutes > 0) out += fmt::format(" (re-routed {} times)", r.reroutes);
      const std::int32_t o = s.occ[next];
      if (o >= 0) {
        out += fmt::format(" held by robot {}{}", o, s.robots[o].phase == Phase::kParked ? " (parked)" : "");
      }
    }
  }
  if (total > listed) out += fmt::format("; and {} more", total - listed);
  // The chain behind the longest wait: who waits for whom, and where it ends.
  std::int32_t worst = -1;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const Robot& r = s.robots[i];
    if (r.phase == Phase::kMoving && (worst < 0 || r.wait > s.robots[worst].wait)) {
      worst = static_cast<std::int32_t>(i);
    }
  }
  if (worst >= 0 && s.robots[worst].wait > 0) {
    out += "; longest wait chain:";
    std::int32_t cur = worst;
    for (int hop = 0; hop < 12 && cur >= 0; ++hop) {
      const Robot& r = s.robots[cur];
      out += fmt::format(" robot {} at {}", cur, at(r.cell));
      if (r.phase != Phase::kMoving) {
        out += " (parked)";
        break;
      }
      if (static_cast<std::size_t>(r.pos) + 1 >= r.route.size()) break;
      const Cell next = r.route[r.pos + 1];
      out += fmt::format(" -> {}", at(next));
      cur = s.occ[next];
      if (cur == worst) {
        out += " (cycle)";
        break;
      }
    }
  }
  return out;
}

}  // namespace tracs::sched
