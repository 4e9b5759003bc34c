#include "server/grpc/session_store.h"
#include "absl/strings/string_view.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <random>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/map/map_json.h"
#include "nlohmann/json.hpp"
#include "server/grpc/durable_file.h"

namespace ltlcg::server {
namespace {

constexpr absl::string_view kSuffix = ".session";

std::string RecordName(const std::string& id) { return absl::StrCat(id, kSuffix); }

// A session map around `prepared`, with its own automaton cache reporting to `observer`.
std::shared_ptr<SessionMap> NewSessionMap(std::shared_ptr<const plan::PreparedMap> prepared,
                                          std::string source, std::int64_t version,
                                          const plan::PlanningDfaCache::LookupObserver& observer) {
  auto m = std::make_shared<SessionMap>();
  m->prepared = std::move(prepared);
  m->automata =
      std::make_shared<plan::PlanningDfaCache>(plan::PlanningDfaCache::kDefaultMaxBytes, observer);
  m->source = std::move(source);
  m->version = version;
  for (auto s : m->prepared->safe) m->num_safe += s != 0;
  return m;
}

}  // namespace

bool IsValidSessionId(const std::string& id) {
  if (id.size() != 32) return false;
  for (char c : id) {
    if (!absl::ascii_isdigit(c) && !(c >= 'a' && c <= 'f')) return false;
  }
  return true;
}

SessionStore::SessionStore(SessionStoreOptions options) : options_(std::move(options)) {
  std::random_device rd;
  id_state_[0] = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  id_state_[1] = (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^
                 static_cast<std::uint64_t>(absl::ToUnixNanos(absl::Now()));
}

std::string SessionStore::NewId() {
  // splitmix64 over a random seed: unique, unguessable enough for ids (auth is the token).
  auto next = [](std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return absl::StrFormat("%016x%016x", next(id_state_[0]), next(id_state_[1]));
}

void SessionStore::NotifySize() {
  if (size_observer_) size_observer_(sessions_.size());
}

std::size_t SessionStore::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return sessions_.size();
}

absl::Status SessionStore::WriteRecord(const Session& session, const SessionMap* map,
                                       const std::string* grid_json) const {
  if (options_.dir.empty()) return absl::OkStatus();
  nlohmann::json j;
  j["id"] = session.id();
  j["name"] = session.name();
  j["create_ns"] = absl::ToUnixNanos(session.create_time());
  j["access_ns"] = absl::ToUnixNanos(session.access_time());
  j["safety_margin"] = session.safety_margin();
  if (map != nullptr) {
    j["version"] = map->version;
    j["source"] = map->source;
    j["map_safety_margin"] = map->prepared->safety_margin;
    j["map"] = grid_json != nullptr ? *grid_json : map::MapToJson(*map->prepared->grid);
  }
  return WriteRecordDurably(options_.dir, RecordName(session.id()), j.dump());
}

absl::Status SessionStore::Load(const MapLoader& loader, std::vector<std::string>* problems) {
  if (options_.dir.empty()) return absl::OkStatus();
  if (::mkdir(options_.dir.c_str(), 0700) != 0 && errno != EEXIST) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create session directory ", options_.dir));
  }
  DIR* d = ::opendir(options_.dir.c_str());
  if (d == nullptr) {
    return absl::FailedPreconditionError(absl::StrCat("cannot open ", options_.dir));
  }
  std::vector<std::string> names;
  while (dirent* e = ::readdir(d)) names.emplace_back(e->d_name);
  ::closedir(d);

  std::lock_guard<std::mutex> lock(mu_);
  for (const std::string& name : names) {
    const std::string path = absl::StrCat(options_.dir, "/", name);
    if (absl::StartsWith(name, ".") && absl::StrContains(name, ".tmp.")) {
      ::unlink(path.c_str());  // an upload that was never acknowledged
      continue;
    }
    if (!absl::EndsWith(name, kSuffix)) continue;
    auto body = ReadRecord(path);
    if (!body.ok()) {
      problems->push_back(std::string(body.status().message()));
      continue;
    }
    auto j = nlohmann::json::parse(*body, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object() || !j.contains("id") || !j["id"].is_string() ||
        !IsValidSessionId(j["id"].get<std::string>()) ||
        RecordName(j["id"].get<std::string>()) != name) {
      problems->push_back(absl::StrCat(path, ": not a session record"));
      continue;
    }
    try {
      auto session = std::make_shared<Session>(
          j["id"].get<std::string>(), j.value("name", ""), j.value("safety_margin", 0.0),
          absl::FromUnixNanos(j.value("create_ns", std::int64_t{0})));
      session->Touch(absl::FromUnixNanos(j.value("access_ns", std::int64_t{0})));
      if (j.contains("map")) {
        auto prepared = loader(j["map"].get<std::string>(), j.value("map_safety_margin", 0.0));
        if (!prepared.ok()) {
          problems->push_back(absl::StrCat(path, ": ", prepared.status().message()));
          continue;
        }
        auto m = NewSessionMap(*prepared, j.value("source", "grid_json"),
                               j.value("version", std::int64_t{1}), options_.on_automaton_lookup);
        total_cells_ += m->prepared->grid->num_cells();
        session->version_ = m->version;
        session->map_ = std::move(m);
      }
      sessions_[session->id()] = std::move(session);
    } catch (const nlohmann::json::exception& e) {  // wrong field types
      problems->push_back(absl::StrCat(path, ": ", e.what()));
    }
  }
  NotifySize();
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<Session>> SessionStore::Create(const std::string& name,
                                                              double safety_margin) {
  if (!std::isfinite(safety_margin) || safety_margin < 0) {
    return absl::InvalidArgumentError("safety_margin_m must be a finite number >= 0");
  }
  if (name.size() > 256) return absl::InvalidArgumentError("name longer than 256 bytes");
  // The slot is reserved under the store's lock, the record is written (and fsynced) outside
  // it, so lookups by every other call never wait for a disk; the session becomes visible
  // once it is durable.
  std::shared_ptr<Session> session;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (static_cast<int>(sessions_.size()) + creating_ >= options_.max_sessions) {
      return absl::ResourceExhaustedError(
          absl::StrCat("session limit reached (--max_sessions=", options_.max_sessions, ")"));
    }
    ++creating_;
    session = std::make_shared<Session>(NewId(), name, safety_margin, absl::Now());
  }
  const absl::Status written = WriteRecord(*session, nullptr, nullptr);
  std::lock_guard<std::mutex> lock(mu_);
  --creating_;
  if (!written.ok()) return written;
  sessions_[session->id()] = session;
  NotifySize();
  return session;
}

absl::StatusOr<std::shared_ptr<Session>> SessionStore::Get(const std::string& id) {
  if (IsValidSessionId(id)) {
    std::lock_guard<std::mutex> lock(mu_);
    if (auto it = sessions_.find(id); it != sessions_.end()) {
      it->second->Touch(absl::Now());
      return it->second;
    }
  }
  return absl::NotFoundError(absl::StrCat("no session '", id, "'"));
}

std::vector<std::shared_ptr<Session>> SessionStore::List() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<std::shared_ptr<Session>> out;
  out.reserve(sessions_.size());
  for (const auto& [id, s] : sessions_) out.push_back(s);
  return out;
}

absl::Status SessionStore::Remove(const std::shared_ptr<Session>& session) {
  std::lock_guard<std::mutex> wlock(session->write_mu_);
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = sessions_.find(session->id());
    if (it == sessions_.end() || it->second != session) {
      return absl::NotFoundError(absl::StrCat("no session '", session->id(), "'"));
    }
    sessions_.erase(it);
    std::lock_guard<std::mutex> slock(session->mu_);
    session->deleted_ = true;
    if (session->map_) total_cells_ -= session->map_->prepared->grid->num_cells();
    NotifySize();
  }
  if (options_.dir.empty()) return absl::OkStatus();
  return RemoveRecordDurably(options_.dir, RecordName(session->id()));
}

absl::Status SessionStore::Delete(const std::string& id) {
  std::shared_ptr<Session> session;
  if (IsValidSessionId(id)) {
    std::lock_guard<std::mutex> lock(mu_);
    if (auto it = sessions_.find(id); it != sessions_.end()) session = it->second;
  }
  if (!session) return absl::NotFoundError(absl::StrCat("no session '", id, "'"));
  return Remove(session);
}

absl::Status SessionStore::SetMap(Session& session,
                                  std::shared_ptr<const plan::PreparedMap> prepared,
                                  const std::string& source, const std::string& grid_json) {
  std::lock_guard<std::mutex> wlock(session.write_mu_);
  std::shared_ptr<const SessionMap> old;
  {
    std::lock_guard<std::mutex> slock(session.mu_);
    if (session.deleted_) {
      return absl::NotFoundError(absl::StrCat("session '", session.id(), "' was deleted"));
    }
    old = session.map_;
  }
  const std::int64_t cells = prepared->grid->num_cells();
  const std::int64_t old_cells = old ? old->prepared->grid->num_cells() : 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (total_cells_ - old_cells + cells > options_.max_total_cells) {
      return absl::ResourceExhaustedError(
          absl::StrCat("map memory budget exhausted: ", total_cells_ - old_cells, " cells held, ",
                       cells, " more would exceed ", options_.max_total_cells));
    }
    total_cells_ += cells - old_cells;  // reserved now, released below if the write fails
  }
  auto m = NewSessionMap(std::move(prepared), source, (old ? old->version : 0) + 1,
                         options_.on_automaton_lookup);
  if (absl::Status s = WriteRecord(session, m.get(), &grid_json); !s.ok()) {
    std::lock_guard<std::mutex> lock(mu_);
    total_cells_ -= cells - old_cells;
    return s;
  }
  std::lock_guard<std::mutex> slock(session.mu_);
  session.version_.store(m->version);
  session.map_ = std::move(m);
  return absl::OkStatus();
}

int SessionStore::EvictExpired(absl::Time now) {
  if (options_.ttl == absl::InfiniteDuration()) return 0;
  int evicted = 0;
  for (const auto& session : List()) {
    if (now - session->access_time() > options_.ttl && Remove(session).ok()) ++evicted;
  }
  return evicted;
}

absl::Status SessionStore::Flush() {
  absl::Status result;
  for (const auto& session : List()) {
    std::lock_guard<std::mutex> wlock(session->write_mu_);
    std::shared_ptr<const SessionMap> map;
    {
      std::lock_guard<std::mutex> slock(session->mu_);
      if (session->deleted_) continue;
      map = session->map_;
    }
    absl::Status s = WriteRecord(*session, map.get(), nullptr);
    if (!s.ok() && result.ok()) result = s;
  }
  return result;
}

}  // namespace ltlcg::server
