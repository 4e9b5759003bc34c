#include "client/ltlcg/loadtest.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "nlohmann/json.hpp"

namespace ltlcg::loadtest {

absl::string_view OpName(Op op) {
  switch (op) {
    case Op::kPlan:
      return "plan";
    case Op::kTranslate:
      return "translate";
    case Op::kUpload:
      return "upload";
    case Op::kSession:
      return "session";
  }
  return "?";
}

absl::string_view RpcName(Op op) {
  switch (op) {
    case Op::kPlan:
      return "Plan";
    case Op::kTranslate:
      return "Translate";
    case Op::kUpload:
      return "UploadMap";
    case Op::kSession:
      return "CreateSession+UploadMap";
  }
  return "?";
}

absl::StatusOr<Mix> ParseMix(absl::string_view text) {
  Mix mix{};
  std::array<bool, kNumOps> seen{};
  if (absl::StripAsciiWhitespace(text).empty()) {
    return absl::InvalidArgumentError("--mix is empty; e.g. plan:70,translate:20,upload:10");
  }
  for (absl::string_view part : absl::StrSplit(text, ',')) {
    part = absl::StripAsciiWhitespace(part);
    std::vector<absl::string_view> kv = absl::StrSplit(part, ':');
    int weight = 0;
    if (kv.size() != 2 || !absl::SimpleAtoi(kv[1], &weight) || weight < 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--mix: '", part, "' is not NAME:WEIGHT with a non-negative integer weight"));
    }
    int index = -1;
    for (int i = 0; i < kNumOps; ++i) {
      if (absl::StripAsciiWhitespace(kv[0]) == OpName(static_cast<Op>(i))) index = i;
    }
    if (index < 0) {
      return absl::InvalidArgumentError(absl::StrCat("--mix: unknown operation '", kv[0],
                                                     "' (plan, translate, upload, session)"));
    }
    if (seen[index]) {
      return absl::InvalidArgumentError(absl::StrCat("--mix: '", kv[0], "' given twice"));
    }
    seen[index] = true;
    mix[index] = weight;
  }
  if (TotalWeight(mix) <= 0) return absl::InvalidArgumentError("--mix: every weight is 0");
  // Guard the sum against overflow (weights are relative; no one needs more than this).
  for (int w : mix) {
    if (w > 1'000'000) return absl::InvalidArgumentError("--mix: weights must be <= 1000000");
  }
  return mix;
}

int TotalWeight(const Mix& mix) {
  int total = 0;
  for (int w : mix) total += w;
  return total;
}

Op PickOp(const Mix& mix, int u) {
  for (int i = 0; i < kNumOps; ++i) {
    if (u < mix[i]) return static_cast<Op>(i);
    u -= mix[i];
  }
  // u beyond the total: the last operation with a weight (callers draw below the total).
  for (int i = kNumOps - 1; i >= 0; --i) {
    if (mix[i] > 0) return static_cast<Op>(i);
  }
  return Op::kPlan;
}

namespace {

bool IsLoopbackIpv4(absl::string_view host) {
  std::vector<absl::string_view> parts = absl::StrSplit(host, '.');
  if (parts.size() != 4) return false;
  for (absl::string_view p : parts) {
    int v = 0;
    if (p.empty() || p.size() > 3 || !absl::SimpleAtoi(p, &v) || v < 0 || v > 255) return false;
  }
  return parts[0] == "127";
}

bool IsLoopbackHost(absl::string_view host) {
  std::string h = absl::AsciiStrToLower(host);
  if (h == "localhost" || h == "localhost." || absl::EndsWith(h, ".localhost")) return true;
  if (h == "::1" || h == "0:0:0:0:0:0:0:1") return true;
  if (absl::StartsWith(h, "::ffff:")) return IsLoopbackIpv4(absl::string_view(h).substr(7));
  return IsLoopbackIpv4(h);
}

// "HOST:PORT", "[V6]:PORT", "HOST" -> HOST (without brackets).
absl::string_view HostOf(absl::string_view hostport) {
  if (absl::ConsumePrefix(&hostport, "[")) {
    const auto close = hostport.find(']');
    if (close == absl::string_view::npos) return "";
    absl::string_view rest = hostport.substr(close + 1);
    if (!rest.empty() && rest[0] != ':') return "";
    return hostport.substr(0, close);
  }
  const auto colon = hostport.find(':');
  if (colon == absl::string_view::npos) return hostport;
  // A bare IPv6 address has several colons and no port.
  if (hostport.find(':', colon + 1) != absl::string_view::npos) return hostport;
  return hostport.substr(0, colon);
}

}  // namespace

bool IsLoopbackTarget(absl::string_view target) {
  target = absl::StripAsciiWhitespace(target);
  if (absl::StartsWith(target, "unix:") || absl::StartsWith(target, "unix-abstract:")) return true;
  if (absl::ConsumePrefix(&target, "dns:")) {
    // dns:[//authority/]host[:port]; an authority names a DNS server, which we do not allow.
    if (absl::ConsumePrefix(&target, "//")) {
      const auto slash = target.find('/');
      if (slash == absl::string_view::npos || slash != 0) return false;
      target.remove_prefix(1);
    }
  } else if (absl::ConsumePrefix(&target, "ipv4:") || absl::ConsumePrefix(&target, "ipv6:")) {
    // A comma-separated address list: every address must be loopback.
    for (absl::string_view addr : absl::StrSplit(target, ',')) {
      absl::string_view host = HostOf(addr);
      if (host.empty() || !IsLoopbackHost(host)) return false;
    }
    return !target.empty();
  }
  absl::string_view host = HostOf(target);
  return !host.empty() && IsLoopbackHost(host);
}

double Percentile(std::vector<double>& samples, double p) {
  if (samples.empty()) return 0;
  std::sort(samples.begin(), samples.end());
  p = std::clamp(p, 0.0, 100.0);
  const double rank = std::ceil(p / 100.0 * static_cast<double>(samples.size()));
  const std::size_t index = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
  return samples[std::min(index, samples.size() - 1)];
}

// --- sample workload -------------------------------------------------------------------------

namespace {

constexpr int kWidth = 48;
constexpr int kHeight = 32;
constexpr int kFree = 0, kWall = 1, kChair = 2, kTable = 3, kTv = 4, kSofa = 5, kKitchen = 6,
              kBed = 7;

// A small deterministic generator (the variant is the seed), so the same variant is the same
// map on every machine.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int Below(int n) { return static_cast<int>(Next() % static_cast<std::uint64_t>(n)); }
};

}  // namespace

std::array<int, 2> SampleStart() { return {4, 15}; }

std::string SampleMapJson(std::uint32_t variant) {
  std::vector<int> cells(kWidth * kHeight, kFree);
  auto set = [&](int col, int row, int cls) { cells[row * kWidth + col] = cls; };
  auto fill = [&](int c0, int r0, int c1, int r1, int cls) {
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) set(c, r, cls);
  };
  // Walls: the outline, the hallway's two sides (rows 12 and 19) and the wall between the
  // left and right rooms (column 24). Rows 13..18 are the hallway.
  fill(0, 0, kWidth - 1, 0, kWall);
  fill(0, kHeight - 1, kWidth - 1, kHeight - 1, kWall);
  fill(0, 0, 0, kHeight - 1, kWall);
  fill(kWidth - 1, 0, kWidth - 1, kHeight - 1, kWall);
  fill(0, 12, kWidth - 1, 12, kWall);
  fill(0, 19, kWidth - 1, 19, kWall);
  fill(24, 0, 24, 12, kWall);
  fill(24, 19, 24, kHeight - 1, kWall);
  // The kitchen (top left) is a traversable region class: being in it is the proposition.
  fill(1, 20, 23, 30, kKitchen);
  // Doors, 1 m wide, from the hallway into each room.
  fill(10, 12, 13, 12, kFree);
  fill(34, 12, 37, 12, kFree);
  fill(10, 19, 13, 19, kKitchen);
  fill(34, 19, 37, 19, kFree);

  SplitMix rng{variant * 0x2545F4914F6CDD1DULL + 1};
  // Living room (top right): a sofa along the back wall, a tv facing it.
  const int sofa = rng.Below(5);
  fill(28 + sofa, 27, 33 + sofa, 28, kSofa);
  const int tv = rng.Below(4);
  fill(38 + tv, 22, 40 + tv, 22, kTv);
  // Dining room (bottom left): a table with a chair on either side, clear of the door.
  const int dx = rng.Below(5), dy = rng.Below(2);
  fill(8 + dx, 4 + dy, 11 + dx, 7 + dy, kTable);
  set(6 + dx, 5 + dy, kChair);
  set(13 + dx, 5 + dy, kChair);
  // Bedroom (bottom right): a bed against the far wall.
  const int bed = rng.Below(3);
  fill(40 + bed, 2, 43 + bed, 6, kBed);

  nlohmann::ordered_json j;
  j["resolution"] = 0.25;
  j["origin"] = {{"x", 0.0}, {"y", 0.0}};
  j["width"] = kWidth;
  j["height"] = kHeight;
  j["classes"] = nlohmann::ordered_json::array({
      {{"id", kFree}, {"name", "free"}, {"traversable", true}},
      {{"id", kWall}, {"name", "null"}, {"traversable", false}},
      {{"id", kChair}, {"name", "chair"}, {"traversable", false}, {"radius", 0.5}},
      {{"id", kTable}, {"name", "table"}, {"traversable", false}, {"radius", 0.6}},
      {{"id", kTv}, {"name", "tv"}, {"traversable", false}, {"radius", 1.0}},
      {{"id", kSofa}, {"name", "sofa"}, {"traversable", false}, {"radius", 0.6}},
      {{"id", kKitchen}, {"name", "kitchen"}, {"traversable", true}, {"radius", 0.0}},
      {{"id", kBed}, {"name", "bed"}, {"traversable", false}, {"radius", 0.6}},
  });
  j["cells"] = cells;
  j["objects"] = nlohmann::ordered_json::array();
  return j.dump();
}

const std::vector<std::string>& SampleFormulas() {
  static const std::vector<std::string> formulas = {
      "F kitchen & F sofa & G !chair",
      "F (tv & F table)",
      "!bed U kitchen",
      "F bed & G !kitchen",
      "F (table & F (sofa & F kitchen)) & G !chair",
      "!sofa U (tv & F (bed & F kitchen))",
  };
  return formulas;
}

const std::vector<std::string>& SampleInstructions() {
  static const std::vector<std::string> instructions = {
      "Go to the kitchen, then sit on the sofa, and never touch the chairs.",
      "Visit the tv, then the table.",
      "Go to the bed but stay out of the kitchen.",
  };
  return instructions;
}

}  // namespace ltlcg::loadtest
