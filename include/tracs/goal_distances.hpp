// Per-robot distances to the goal along the routing graph's allowed moves, filled lazily by a
// backward BFS from each goal (as lacam3's DistTable does on undirected grids). PIBT and LaCAM
// rank a robot's next cells by these distances; on a directed graph the distance from a cell
// to the goal is not the distance back, so the search runs over moves *into* each cell.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tracs/routing_graph.hpp"

namespace tracs {

// The free cells of a routing graph as dense ids 0..size()-1, with the allowed moves out of and
// into each cell (at most four of each).
class MoveTable {
 public:
  explicit MoveTable(const RoutingGraph& graph);

  std::int32_t size() const { return static_cast<std::int32_t>(cell_.size()); }
  std::int32_t id(Cell c) const { return id_[c]; }                   // -1 for blocked cells
  std::vector<std::int32_t> ids(std::span<const Cell> cells) const;  // id() of each
  Cell cell(std::int32_t v) const { return cell_[v]; }
  std::span<const std::int32_t> out(std::int32_t v) const {
    return {out_.data() + 4 * static_cast<std::size_t>(v), out_count_[v]};
  }
  std::span<const std::int32_t> in(std::int32_t v) const {
    return {in_.data() + 4 * static_cast<std::size_t>(v), in_count_[v]};
  }

 private:
  std::vector<std::int32_t> id_;
  std::vector<Cell> cell_;
  std::vector<std::int32_t> out_, in_;
  std::vector<std::uint8_t> out_count_, in_count_;
};

class GoalDistances {
 public:
  static constexpr std::uint32_t kUnreachable = 0xFFFFFFFFu;

  // goals: dense ids (MoveTable::id) of the robots' goals. With goal_penalty > 0, entering
  // another robot's goal costs 1 + goal_penalty: under `stay` those cells end up occupied, and
  // a way round them is worth some extra moves (the distances then come from a lazy Dijkstra).
  GoalDistances(const MoveTable& moves, std::vector<std::int32_t> goals, int goal_penalty = 0);

  // Moves from dense cell v to robot i's goal, kUnreachable when there is no way.
  std::uint32_t get(std::size_t i, std::int32_t v);
  // Cells with (*blocked)[v] != 0 are walls for tables started from now on (nullptr: none);
  // the mask must outlive this object. Used where parked robots are obstacles for good.
  void set_blocked(const std::vector<std::uint8_t>* blocked) { blocked_ = blocked; }
  // Robot i's whole table, the search run to its end (dist[v] == kUnreachable: no way); the
  // safe-interval searches read through lazy() instead. Valid until the next call for another robot when the
  // tables are past the memory bound.
  std::span<const std::uint32_t> table(std::size_t i);

 private:
  struct Table;

 public:
  // A robot's distances as a search reads them: at() returns a cell's distance from the table,
  // going on with the backward BFS when the cell is not labelled yet; operator[] reads one
  // that at() has returned before. The safe-interval searches of the replanning label 56-57%
  // of their tables (warehouse-10-20-10-2-1, N = 1000), so they need not run them to their end.
  class Lazy {
   public:
    // A whole table (a span of table()'s kind): at() only reads.
    Lazy(std::span<const std::uint32_t> whole) : dist_(whole.data()) {}  // NOLINT: a view of it
    std::uint32_t at(std::int32_t v) const {
      const std::uint32_t d = dist_[v];
      return d != kUnreachable || table_ == nullptr ? d : owner_->label(*table_, v);
    }
    std::uint32_t operator[](std::int32_t v) const { return dist_[v]; }
    const std::uint32_t* data() const { return dist_; }

   private:
    friend class GoalDistances;
    Lazy(const std::uint32_t* dist, const GoalDistances* owner, Table* table)
        : dist_(dist), owner_(owner), table_(table) {}
    const std::uint32_t* dist_;
    const GoalDistances* owner_ = nullptr;
    Table* table_ = nullptr;
  };
  // Robot i's table, started if it was not, read through Lazy. Valid, like table(), until the
  // next call for another robot when the tables are past the memory bound.
  Lazy lazy(std::size_t i);
  // Tables that table() starts past `bytes` in all are not kept: one scratch table is filled
  // again per call (0, the default: no bound; with a goal penalty every table is kept). A 10k fleet on a
  // 143k-cell map would need 5.7 GB.
  void set_memory_bound(std::size_t bytes) { max_bytes_ = bytes; }
  // True when robot i's table has been started (and is kept): get(i, .) then costs little.
  bool has_table(std::size_t i) const { return !tables_[i].dist.empty(); }
  // Drops robot i's table; the next get(i, .) starts it again (after the mask changed).
  void reset(std::size_t i);
  // Bytes of one robot's table once started (distances, and the settled flags with a penalty).
  std::size_t table_bytes() const {
    return static_cast<std::size_t>(moves_->size()) * (sizeof(std::uint32_t) + (goal_penalty_ > 0 ? 1 : 0));
  }
  // Bytes held by the tables started so far.
  std::size_t bytes() const { return started_ * table_bytes(); }

 private:
  struct Table {
    std::vector<std::uint32_t> dist;
    // BFS (no penalty): the cells labelled but not yet expanded, in order; empty once the
    // table is whole. The BFS itself runs in queue_, shared by all tables.
    std::vector<std::int32_t> frontier;
    std::vector<std::uint64_t> heap;  // (distance << 32 | cell), Dijkstra (penalty)
    std::vector<std::uint8_t> settled;
  };
  std::uint32_t get_weighted(std::size_t i, std::int32_t v);
  void start(std::size_t i, Table& t) const;
  // Goes on with robot t's BFS until `until` is labelled (until < 0: to the end).
  void run_bfs(Table& t, std::int32_t until) const;
  std::uint32_t label(Table& t, std::int32_t v) const {
    run_bfs(t, v);
    return t.dist[static_cast<std::size_t>(v)];
  }
  // The table that table() or lazy() use for robot i: its own, or the scratch one past the
  // memory bound; started when it was not.
  Table& open_table(std::size_t i);

  const MoveTable* moves_;
  std::vector<std::int32_t> goals_;
  int goal_penalty_;
  bool walled(std::int32_t v) const { return blocked_ != nullptr && (*blocked_)[v] != 0; }

  std::vector<std::uint8_t> is_goal_;  // per dense cell
  const std::vector<std::uint8_t>* blocked_ = nullptr;
  std::vector<Table> tables_;
  std::size_t started_ = 0;
  std::size_t max_bytes_ = 0;
  Table scratch_;                            // table() past the memory bound
  mutable std::vector<std::int32_t> queue_;  // run_bfs()'s queue, of every table in turn
  // The cells the scratch table has labelled, to clear for its next robot.
  mutable std::vector<std::int32_t> scratch_labelled_;
  std::size_t scratch_owner_ = static_cast<std::size_t>(-1);
};

}  // namespace tracs
