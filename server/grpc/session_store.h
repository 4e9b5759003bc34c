// Sessions: each holds one prepared map (grid + labels + safe cells, computed once per upload)
// and survives restarts when the store has a directory.
//
// Durability contract: Create and SetMap return only after the session's record is on disk
// (durable_file.h), so every acknowledged call survives a crash; records that fail their
// checksum are refused at start-up and reported, never half-loaded. Access times are kept in
// memory and written back by Flush (graceful shutdown), so reads never touch the disk.
//
// Limits: number of sessions, and the total number of map cells over all sessions (the bulk of
// the memory a session holds). TTL: a session unused for `ttl` is evicted by EvictExpired.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "core/map/semantic_octree.h"
#include "core/plan/planning_dfa_cache.h"
#include "core/plan/task_planner.h"

namespace ltlcg::server {

// One uploaded map, immutable once published (readers keep it alive by shared_ptr while a new
// upload replaces it).
struct SessionMap {
  std::shared_ptr<const plan::PreparedMap> prepared;
  // The planning automata of this map's Plan and Execute calls, by formula: a new map (a new
  // SessionMap) starts a new cache, as its letters differ.
  std::shared_ptr<plan::PlanningDfaCache> automata = std::make_shared<plan::PlanningDfaCache>();
  std::string source;        // "grid_json" | "octomap_bt" | "octomap_ot" | "point_cloud"
  std::int64_t version = 0;  // 1 for the first upload into the session
  std::int32_t num_safe = 0;
};

// The 3D side of a session's point-cloud mapping: the semantic octree that successive
// StreamPointCloud calls fuse into (its 2D projection is the session's map). `mu` serialises
// fusions and map replacements of the session so that scans accumulate in order and an upload
// of a whole map drops the octree it replaces. In memory only: what persists is the projected
// map, so after a restart a stream into a map fused before it needs `reset` (StreamPointCloud
// refuses to replace that map with its own scans alone).
struct FusedPointCloud {
  std::mutex mu;
  std::unique_ptr<map::SemanticOctree> octree;  // guarded by mu; null before the first stream
};

class Session {
 public:
  Session(std::string id, std::string name, double safety_margin, absl::Time create_time)
      : id_(std::move(id)),
        name_(std::move(name)),
        safety_margin_(safety_margin),
        create_time_(create_time),
        access_ns_(absl::ToUnixNanos(create_time)) {}

  const std::string& id() const { return id_; }
  const std::string& name() const { return name_; }
  double safety_margin() const { return safety_margin_; }
  absl::Time create_time() const { return create_time_; }
  absl::Time access_time() const { return absl::FromUnixNanos(access_ns_.load()); }
  void Touch(absl::Time now) { access_ns_.store(absl::ToUnixNanos(now)); }

  // The current map, or null before the first upload.
  std::shared_ptr<const SessionMap> map() const {
    std::lock_guard<std::mutex> lock(mu_);
    return map_;
  }
  // Cheap change detection for Execute (0 = no map).
  std::int64_t map_version() const { return version_.load(); }

  FusedPointCloud& point_cloud() { return point_cloud_; }

 private:
  friend class SessionStore;
  const std::string id_, name_;
  const double safety_margin_;
  const absl::Time create_time_;
  std::atomic<std::int64_t> access_ns_;
  std::atomic<std::int64_t> version_{0};
  // Lock order: write_mu_, then the store's mutex, then mu_. write_mu_ serialises everything
  // that writes this session's record (uploads, deletion, flush), so a deleted session's record
  // can never be resurrected by an upload finishing late.
  std::mutex write_mu_;
  mutable std::mutex mu_;  // guards map_ and deleted_ (held briefly)
  std::shared_ptr<const SessionMap> map_;
  bool deleted_ = false;
  FusedPointCloud point_cloud_;
};

struct SessionStoreOptions {
  std::string dir;                                // empty: in memory only
  absl::Duration ttl = absl::InfiniteDuration();  // idle time before eviction
  int max_sessions = 1000;
  std::int64_t max_total_cells = 200'000'000;  // over all sessions' maps
  // Hears of every lookup in every session map's automaton cache (the server's metrics).
  plan::PlanningDfaCache::LookupObserver on_automaton_lookup;
};

// Rebuilds a session's map from its persisted grid JSON (the server supplies parsing and
// preparation so the store stays independent of map formats).
using MapLoader = std::function<absl::StatusOr<std::shared_ptr<const plan::PreparedMap>>(
    const std::string& grid_json, double safety_margin)>;

class SessionStore {
 public:
  explicit SessionStore(SessionStoreOptions options);

  // Loads every record in the directory (no-op without one). Damaged or unreadable records are
  // skipped and described in `problems`; they stay on disk for inspection.
  absl::Status Load(const MapLoader& loader, std::vector<std::string>* problems);

  // RESOURCE_EXHAUSTED at max_sessions; INVALID_ARGUMENT for a negative or non-finite margin.
  absl::StatusOr<std::shared_ptr<Session>> Create(const std::string& name, double safety_margin);
  // NOT_FOUND for unknown ids; refreshes the access time.
  absl::StatusOr<std::shared_ptr<Session>> Get(const std::string& id);
  std::vector<std::shared_ptr<Session>> List() const;
  absl::Status Delete(const std::string& id);

  // Publishes a new map: checks the cell budget, writes the record (grid_json is the canonical
  // JSON of the map), then swaps it in. On any error nothing changes.
  absl::Status SetMap(Session& session, std::shared_ptr<const plan::PreparedMap> prepared,
                      const std::string& source, const std::string& grid_json);

  // Drops sessions idle longer than the TTL; returns how many.
  int EvictExpired(absl::Time now);
  // Writes back access times (graceful shutdown).
  absl::Status Flush();

  std::size_t size() const;
  // Called with the number of live sessions after every change (metrics gauge).
  void set_size_observer(std::function<void(std::size_t)> observer) {
    size_observer_ = std::move(observer);
  }

 private:
  absl::Status WriteRecord(const Session& session, const SessionMap* map,
                           const std::string* grid_json) const;
  std::string NewId();
  void NotifySize();
  absl::Status Remove(const std::shared_ptr<Session>& session);

  SessionStoreOptions options_;
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<Session>> sessions_;
  int creating_ = 0;  // Create()s that hold a slot while their record is written
  std::int64_t total_cells_ = 0;
  std::uint64_t id_state_[2];
  std::function<void(std::size_t)> size_observer_;
};

// Session ids are 32 lowercase hex digits; anything else is NOT_FOUND without a lookup (ids
// become file names, so this also keeps paths out of them).
bool IsValidSessionId(const std::string& id);

}  // namespace ltlcg::server
