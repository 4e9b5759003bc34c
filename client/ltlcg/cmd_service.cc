// The operator commands over gRPC (ltlcodegen.v1.PlannerService and grpc.health.v1):
//
//   ltlcg health [--service NAME]                       exit 0 iff SERVING
//   ltlcg session create [--name N] [--safety-margin M]
//   ltlcg session list
//   ltlcg session get ID | ltlcg session delete ID
//   ltlcg map upload --session ID [--safety-margin M] FILE   (.json, .yaml ROS map, .bt/.ot)
//   ltlcg rpc translate --session ID --instruction TEXT [--mode codegen|direct] [--samples N]
//                       [--start X,Y]
//   ltlcg rpc plan --session ID (--formula F | --instruction TEXT) --start X,Y
//                  [--connectivity 8|4] [--mode codegen|direct]
//
// Every command takes --target HOST:PORT (default 127.0.0.1:50051), --token_file F, --tls_ca F,
// --timeout SECONDS and --json. `rpc plan --json` prints the `ltlcg plan --json` object
// ({"status":"OK","cost":..,"cells":[[col,row],..],"waypoints":[[x,y],..],"expanded":..,
// "automaton_states":..,"timings":{..}} or {"status":"INFEASIBLE","diagnosis":".."}) plus
// "formula", "formula_lbt", "states" and, for instructions, "translation". Other --json output
// is the proto message in proto3 JSON with the proto field names ("session_id", ...).
// Exit codes: 0 ok (and a diagnosed infeasibility), 2 bad input (INVALID_ARGUMENT, NOT_FOUND,
// unreadable files), 1 everything else (unreachable server, UNAVAILABLE, a translation that
// found no formula).
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "client/rpc/channel.h"
#include "core/map/load.h"
#include "core/map/map_json.h"
#include "google/protobuf/util/json_util.h"
#include "google/rpc/status.pb.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "ltlcodegen/v1/planner.grpc.pb.h"
#include "nlohmann/json.hpp"

namespace ltlcg::cli {
namespace {

namespace pb = ::ltlcodegen::v1;
using client::RpcClient;

// Above this, maps go through UploadMapStream in kChunkBytes pieces (the unary call would hit
// the message size limit first).
constexpr std::size_t kStreamAboveBytes = 3 << 20;
constexpr std::size_t kChunkBytes = 1 << 20;

const std::set<std::string> kCommonValueFlags = {"target", "token_file", "tls_ca", "timeout"};

// A parsed command line plus the connection it asks for.
struct Invocation {
  std::string name;  // "session create", for messages
  Args args;
  RpcClient client;
  std::chrono::milliseconds timeout{0};
  bool json = false;
};

int BadInput(const std::string& name, const std::string& problem) {
  std::cerr << "ltlcg " << name << ": " << problem << "\n";
  return kExitBadInput;
}

int FailGrpc(const std::string& name, const grpc::Status& s, const std::string& target) {
  std::cerr << "ltlcg " << name << ": " << target << ": " << client::FromGrpc(s).ToString() << "\n";
  return s.error_code() == grpc::StatusCode::INVALID_ARGUMENT ||
                 s.error_code() == grpc::StatusCode::NOT_FOUND
             ? kExitBadInput
             : kExitFailure;
}

// Parses the command's own flags plus the common ones and connects; nullopt + exit code on
// bad input.
std::optional<Invocation> Prepare(const std::string& name, const std::vector<std::string>& argv,
                                  std::set<std::string> value_flags, int* exit_code,
                                  std::set<std::string> bool_flags = {}) {
  value_flags.insert(kCommonValueFlags.begin(), kCommonValueFlags.end());
  bool_flags.insert("json");
  auto args = Args::Parse(argv, value_flags, bool_flags);
  if (!args.ok()) {
    *exit_code = BadInput(name, std::string(args.status().message()));
    return std::nullopt;
  }
  client::ChannelOptions options;
  options.target = args->GetOr("target", options.target);
  options.token_file = args->GetOr("token_file", "");
  options.tls_ca = args->GetOr("tls_ca", "");
  auto timeout = args->GetDouble("timeout", 60.0);
  if (!timeout.ok() || !(*timeout > 0)) {
    *exit_code = BadInput(name, "--timeout must be a positive number of seconds");
    return std::nullopt;
  }
  auto client = RpcClient::Create(options);
  if (!client.ok()) {
    *exit_code = BadInput(name, std::string(client.status().message()));
    return std::nullopt;
  }
  Invocation inv{name, *std::move(args), *std::move(client),
                 std::chrono::milliseconds(static_cast<std::int64_t>(*timeout * 1000)), false};
  inv.json = inv.args.Has("json");
  return inv;
}

std::string ToJson(const google::protobuf::Message& m) {
  google::protobuf::util::JsonPrintOptions o;
  o.preserve_proto_field_names = true;
  o.always_print_primitive_fields = true;
  std::string out;
  (void)google::protobuf::util::MessageToJsonString(m, &out, o);
  return out;
}

std::string TargetOf(const Invocation& inv) { return inv.args.GetOr("target", "127.0.0.1:50051"); }

// "X,Y" in metres.
std::optional<pb::Pose> ParsePosition(const std::string& text) {
  std::vector<std::string> parts = absl::StrSplit(text, ',');
  double x = 0, y = 0;
  if (parts.size() != 2 || !absl::SimpleAtod(parts[0], &x) || !absl::SimpleAtod(parts[1], &y)) {
    return std::nullopt;
  }
  pb::Pose pose;
  pose.mutable_position()->set_x(x);
  pose.mutable_position()->set_y(y);
  return pose;
}

std::optional<pb::TranslateMode> ParseMode(const std::string& text) {
  if (text == "codegen") return pb::TRANSLATE_MODE_CODEGEN;
  if (text == "direct") return pb::TRANSLATE_MODE_DIRECT;
  return std::nullopt;
}

// The map's safe cells as the session and upload lines show them.
std::string SafeCellsSummary(const pb::MapInfo& m) {
  return absl::StrCat(m.num_safe_cells(), " safe cells (margin ", m.safety_margin_m(), " m) in ",
                      m.num_safe_components(), " components (largest ", m.largest_component_cells(),
                      ")");
}

std::string SessionLine(const pb::Session& s) {
  std::string line =
      absl::StrCat(s.session_id(), "  name=\"", s.name(), "\"  margin=", s.safety_margin_m(), "m");
  if (s.has_map()) {
    const pb::MapInfo& m = s.map();
    absl::StrAppend(&line, "  map ", m.width(), "x", m.height(), "@", m.resolution(), "m v",
                    m.version(), " (", m.source(), ", ", SafeCellsSummary(m), "; ",
                    absl::StrJoin(m.propositions(), ","), ")");
  } else {
    absl::StrAppend(&line, "  no map");
  }
  return line;
}

// --- health ----------------------------------------------------------------------------------

int RunHealth(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("health", argv, {"service"}, &code);
  if (!inv) return code;
  auto stub = grpc::health::v1::Health::NewStub(inv->client.channel());
  grpc::health::v1::HealthCheckRequest req;
  req.set_service(inv->args.GetOr("service", ""));
  grpc::health::v1::HealthCheckResponse resp;
  // Health checks must answer fast: a short default deadline unless --timeout is given.
  auto ctx = inv->client.NewContext(inv->args.Has("timeout") ? inv->timeout
                                                             : std::chrono::milliseconds(3000));
  grpc::Status s = stub->Check(ctx.get(), req, &resp);
  if (!s.ok()) return FailGrpc("health", s, TargetOf(*inv));
  const std::string status =
      grpc::health::v1::HealthCheckResponse::ServingStatus_Name(resp.status());
  if (inv->json) {
    std::cout << ToJson(resp) << "\n";
  } else {
    std::cout << status << "\n";
  }
  return resp.status() == grpc::health::v1::HealthCheckResponse::SERVING ? kExitOk : kExitFailure;
}

// --- sessions --------------------------------------------------------------------------------

int RunSessionCreate(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("session create", argv, {"name", "safety-margin"}, &code);
  if (!inv) return code;
  pb::CreateSessionRequest req;
  req.set_name(inv->args.GetOr("name", ""));
  auto margin = inv->args.GetDouble("safety-margin", 0.0);
  if (!margin.ok()) return BadInput(inv->name, std::string(margin.status().message()));
  req.set_safety_margin_m(*margin);
  pb::Session resp;
  auto ctx = inv->client.NewContext(inv->timeout);
  grpc::Status s =
      pb::PlannerService::NewStub(inv->client.channel())->CreateSession(ctx.get(), req, &resp);
  if (!s.ok()) return FailGrpc(inv->name, s, TargetOf(*inv));
  std::cout << (inv->json ? ToJson(resp) : resp.session_id()) << "\n";
  return kExitOk;
}

int RunSessionList(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("session list", argv, {}, &code);
  if (!inv) return code;
  pb::ListSessionsResponse resp;
  auto ctx = inv->client.NewContext(inv->timeout);
  grpc::Status s = pb::PlannerService::NewStub(inv->client.channel())
                       ->ListSessions(ctx.get(), pb::ListSessionsRequest(), &resp);
  if (!s.ok()) return FailGrpc(inv->name, s, TargetOf(*inv));
  if (inv->json) {
    std::cout << ToJson(resp) << "\n";
  } else {
    for (const pb::Session& session : resp.sessions()) std::cout << SessionLine(session) << "\n";
  }
  return kExitOk;
}

// The session id: the single positional argument or --session.
std::optional<std::string> SessionId(const Invocation& inv) {
  if (auto s = inv.args.Get("session")) return s;
  if (inv.args.positional().size() == 1) return inv.args.positional()[0];
  return std::nullopt;
}

int RunSessionGet(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("session get", argv, {"session"}, &code);
  if (!inv) return code;
  auto id = SessionId(*inv);
  if (!id) return BadInput(inv->name, "usage: ltlcg session get ID");
  pb::GetSessionRequest req;
  req.set_session_id(*id);
  pb::Session resp;
  auto ctx = inv->client.NewContext(inv->timeout);
  grpc::Status s =
      pb::PlannerService::NewStub(inv->client.channel())->GetSession(ctx.get(), req, &resp);
  if (!s.ok()) return FailGrpc(inv->name, s, TargetOf(*inv));
  std::cout << (inv->json ? ToJson(resp) : SessionLine(resp)) << "\n";
  return kExitOk;
}

int RunSessionDelete(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("session delete", argv, {"session"}, &code);
  if (!inv) return code;
  auto id = SessionId(*inv);
  if (!id) return BadInput(inv->name, "usage: ltlcg session delete ID");
  pb::DeleteSessionRequest req;
  req.set_session_id(*id);
  pb::DeleteSessionResponse resp;
  auto ctx = inv->client.NewContext(inv->timeout);
  grpc::Status s =
      pb::PlannerService::NewStub(inv->client.channel())->DeleteSession(ctx.get(), req, &resp);
  if (!s.ok()) return FailGrpc(inv->name, s, TargetOf(*inv));
  std::cout << (inv->json ? absl::StrCat("{\"session_id\":\"", *id, "\",\"deleted\":true}")
                          : absl::StrCat("deleted ", *id))
            << "\n";
  return kExitOk;
}

// --- map upload ------------------------------------------------------------------------------

int RunMapUpload(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("map upload", argv, {"session", "safety-margin"}, &code);
  if (!inv) return code;
  auto session = inv->args.Get("session");
  if (!session || inv->args.positional().size() != 1) {
    return BadInput(inv->name, "usage: ltlcg map upload --session ID [--safety-margin M] FILE");
  }
  const std::string path = inv->args.positional()[0];
  auto margin = inv->args.GetDouble("safety-margin", 0.0);
  if (!margin.ok()) return BadInput(inv->name, std::string(margin.status().message()));
  // Parse locally first: a broken file gets a precise error without a round trip, and formats
  // the proto has no field for (ROS map_server YAML) are sent as the interchange JSON.
  auto grid = map::LoadMapFile(path);
  if (!grid.ok()) return BadInput(inv->name, absl::StrCat(path, ": ", grid.status().message()));
  pb::MapFormat format = pb::MAP_FORMAT_GRID_JSON;
  std::string bytes;
  const auto ends_with = [&](const char* ext) {
    return path.size() >= std::strlen(ext) &&
           path.compare(path.size() - std::strlen(ext), std::string::npos, ext) == 0;
  };
  if (ends_with(".bt") || ends_with(".ot")) {
    format = ends_with(".bt") ? pb::MAP_FORMAT_OCTOMAP_BT : pb::MAP_FORMAT_OCTOMAP_OT;
    auto raw = map::ReadFileBytes(path);
    if (!raw.ok()) return BadInput(inv->name, std::string(raw.status().message()));
    bytes = *std::move(raw);
  } else if (ends_with(".json")) {
    auto raw = map::ReadFileBytes(path);
    if (!raw.ok()) return BadInput(inv->name, std::string(raw.status().message()));
    bytes = *std::move(raw);
  } else {
    bytes = map::MapToJson(*grid);
  }

  auto stub = pb::PlannerService::NewStub(inv->client.channel());
  pb::UploadMapResponse resp;
  auto ctx = inv->client.NewContext(inv->timeout);
  grpc::Status s;
  if (bytes.size() <= kStreamAboveBytes) {
    pb::UploadMapRequest req;
    req.set_session_id(*session);
    req.set_safety_margin_m(*margin);
    if (format == pb::MAP_FORMAT_GRID_JSON) {
      req.set_grid_json(bytes);
    } else {
      req.mutable_octomap()->set_format(format);
      req.mutable_octomap()->set_data(bytes);
    }
    s = stub->UploadMap(ctx.get(), req, &resp);
  } else {
    auto writer = stub->UploadMapStream(ctx.get(), &resp);
    for (std::size_t off = 0; off < bytes.size(); off += kChunkBytes) {
      pb::UploadMapChunk chunk;
      if (off == 0) {
        chunk.mutable_header()->set_session_id(*session);
        chunk.mutable_header()->set_format(format);
        chunk.mutable_header()->set_safety_margin_m(*margin);
        chunk.mutable_header()->set_total_bytes(bytes.size());
      }
      chunk.set_data(bytes.substr(off, kChunkBytes));
      if (!writer->Write(chunk)) break;  // the server ended the call; Finish says why
    }
    writer->WritesDone();
    s = writer->Finish();
  }
  if (!s.ok()) return FailGrpc(inv->name, s, TargetOf(*inv));
  if (inv->json) {
    std::cout << ToJson(resp) << "\n";
  } else {
    const pb::MapInfo& m = resp.map();
    std::cout << "uploaded " << path << " to " << *session << ": " << m.width() << "x" << m.height()
              << " cells @ " << m.resolution() << " m, " << m.num_labels() << " labels, "
              << SafeCellsSummary(m) << ", version " << m.version() << ", propositions "
              << absl::StrJoin(m.propositions(), ",") << " (" << resp.prepare_ms() << " ms)\n";
  }
  return kExitOk;
}

// --- translate / plan ------------------------------------------------------------------------

std::string ShortStatus(pb::TranslationStatus s) {
  std::string name = pb::TranslationStatus_Name(s);
  const std::string prefix = "TRANSLATION_STATUS_";
  return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
}

int RunRpcTranslate(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("rpc translate", argv,
                     {"session", "instruction", "objects", "mode", "samples", "start"}, &code);
  if (!inv) return code;
  auto instruction = inv->args.Get("instruction");
  if (!instruction) return BadInput(inv->name, "--instruction is required");
  pb::TranslateRequest req;
  req.set_session_id(inv->args.GetOr("session", ""));
  req.set_instruction(*instruction);
  if (auto objects = inv->args.Get("objects")) {
    for (auto o : absl::StrSplit(*objects, ',', absl::SkipEmpty())) req.add_objects(std::string(o));
  }
  auto mode = ParseMode(inv->args.GetOr("mode", "codegen"));
  if (!mode) return BadInput(inv->name, "--mode must be codegen or direct");
  req.set_mode(*mode);
  auto samples = inv->args.GetInt("samples", 1);
  if (!samples.ok()) return BadInput(inv->name, std::string(samples.status().message()));
  req.set_samples(*samples);
  if (auto start = inv->args.Get("start")) {
    auto pose = ParsePosition(*start);
    if (!pose) return BadInput(inv->name, "--start must be X,Y in metres, got '" + *start + "'");
    *req.mutable_start() = *pose;
  }
  pb::TranslateResponse resp;
  auto ctx = inv->client.NewContext(inv->timeout);
  grpc::Status s =
      pb::PlannerService::NewStub(inv->client.channel())->Translate(ctx.get(), req, &resp);
  if (!s.ok()) return FailGrpc(inv->name, s, TargetOf(*inv));
  if (inv->json) {
    std::cout << ToJson(resp) << "\n";
  } else {
    std::cout << ShortStatus(resp.status()) << ": " << resp.formula() << "\n";
    if (!resp.message().empty()) std::cout << "message: " << resp.message() << "\n";
    std::cout << "rephrased: " << resp.rephrased() << "\nattempts: " << resp.attempts_size()
              << ", llm " << resp.llm_ms() << " ms, model " << resp.model() << "\n";
  }
  if (resp.status() != pb::TRANSLATION_STATUS_OK) {
    std::cerr << "ltlcg rpc translate: " << ShortStatus(resp.status()) << ": " << resp.message()
              << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

// The FAILED_PRECONDITION diagnosis of an infeasible task, if the status carries one.
std::optional<pb::PlanDiagnosis> Diagnosis(const grpc::Status& s) {
  if (s.error_code() != grpc::StatusCode::FAILED_PRECONDITION || s.error_details().empty()) {
    return std::nullopt;
  }
  google::rpc::Status details;
  if (!details.ParseFromString(s.error_details())) return std::nullopt;
  for (const auto& any : details.details()) {
    pb::PlanDiagnosis d;
    if (any.UnpackTo(&d)) return d;
  }
  return std::nullopt;
}

int RunRpcPlan(const std::vector<std::string>& argv) {
  int code = 0;
  auto inv = Prepare("rpc plan", argv,
                     {"session", "formula", "instruction", "start", "connectivity", "mode"}, &code);
  if (!inv) return code;
  auto session = inv->args.Get("session");
  auto formula = inv->args.Get("formula");
  auto instruction = inv->args.Get("instruction");
  auto start = inv->args.Get("start");
  if (!session || !start || formula.has_value() == instruction.has_value()) {
    return BadInput(inv->name,
                    "usage: ltlcg rpc plan --session ID (--formula F | --instruction TEXT) "
                    "--start X,Y [--connectivity 8|4]");
  }
  pb::PlanRequest req;
  req.set_session_id(*session);
  if (formula) req.set_formula(*formula);
  if (instruction) req.set_instruction(*instruction);
  auto pose = ParsePosition(*start);
  if (!pose) return BadInput(inv->name, "--start must be X,Y in metres, got '" + *start + "'");
  *req.mutable_start() = *pose;
  const std::string conn = inv->args.GetOr("connectivity", "8");
  if (conn != "8" && conn != "4") return BadInput(inv->name, "--connectivity must be 8 or 4");
  req.mutable_options()->set_connectivity(conn == "8" ? pb::CONNECTIVITY_8 : pb::CONNECTIVITY_4);
  auto mode = ParseMode(inv->args.GetOr("mode", "codegen"));
  if (!mode) return BadInput(inv->name, "--mode must be codegen or direct");
  req.mutable_options()->set_mode(*mode);

  pb::PlanResponse resp;
  auto ctx = inv->client.NewContext(inv->timeout);
  grpc::Status s = pb::PlannerService::NewStub(inv->client.channel())->Plan(ctx.get(), req, &resp);
  if (!s.ok()) {
    // An infeasible task is an answer, not a failure (as in the local `ltlcg plan`).
    if (auto d = Diagnosis(s)) {
      if (inv->json) {
        nlohmann::ordered_json out;
        out["status"] = "INFEASIBLE";
        out["diagnosis"] = d->diagnosis();
        out["formula"] = d->formula();
        std::cout << out.dump() << "\n";
      } else {
        std::cout << "INFEASIBLE: " << d->diagnosis() << "\n";
      }
      return kExitOk;
    }
    return FailGrpc(inv->name, s, TargetOf(*inv));
  }
  if (inv->json) {
    nlohmann::ordered_json out;
    out["status"] = "OK";
    out["cost"] = resp.cost();
    out["cells"] = nlohmann::ordered_json::array();
    for (const auto& c : resp.cells()) out["cells"].push_back({c.col(), c.row()});
    out["waypoints"] = nlohmann::ordered_json::array();
    for (const auto& w : resp.waypoints()) out["waypoints"].push_back({w.x(), w.y()});
    out["expanded"] = resp.expanded();
    out["automaton_states"] = resp.automaton_states();
    out["timings"] = {{"translate_ms", resp.timings().translate_ms()},
                      {"prepare_ms", resp.timings().prepare_ms()},
                      {"search_ms", resp.timings().search_ms()},
                      {"total_ms", resp.timings().total_ms()}};
    out["formula"] = resp.formula();
    out["formula_lbt"] = resp.formula_lbt();
    out["states"] = std::vector<int>(resp.states().begin(), resp.states().end());
    if (resp.has_translation()) {
      out["translation"] = nlohmann::ordered_json::parse(ToJson(resp.translation()));
    }
    std::cout << out.dump() << "\n";
    return kExitOk;
  }
  std::cout << "OK: " << resp.formula() << ": cost " << resp.cost() << " m, " << resp.cells_size()
            << " cells, " << resp.waypoints_size() << " waypoints\n";
  std::cout << "waypoints:";
  for (const auto& w : resp.waypoints()) std::cout << " (" << w.x() << ", " << w.y() << ")";
  std::cout << "\nexpanded " << resp.expanded() << " nodes, automaton " << resp.automaton_states()
            << " states; total " << resp.timings().total_ms() << " ms\n";
  return kExitOk;
}

constexpr char kCommon[] = " [--target HOST:PORT] [--token_file F] [--tls_ca F] [--json]";

Registration health_reg("health", absl::StrCat("gRPC health check; exit 0 iff SERVING", kCommon),
                        RunHealth);
Registration create_reg("session create",
                        absl::StrCat("create a session [--name N] [--safety-margin M]", kCommon),
                        RunSessionCreate);
Registration list_reg("session list", absl::StrCat("list the sessions", kCommon), RunSessionList);
Registration get_reg("session get", absl::StrCat("show one session: ID", kCommon), RunSessionGet);
Registration delete_reg("session delete", absl::StrCat("delete a session: ID", kCommon),
                        RunSessionDelete);
Registration upload_reg("map upload",
                        absl::StrCat("upload a map file (.json, .yaml, .bt, .ot) into a session: "
                                     "--session ID FILE [--safety-margin M]",
                                     kCommon),
                        RunMapUpload);
Registration translate_reg(
    "rpc translate",
    absl::StrCat("instruction -> LTL on the server: --session ID --instruction TEXT", kCommon),
    RunRpcTranslate);
Registration plan_reg("rpc plan",
                      absl::StrCat("plan on the server: --session ID (--formula F | --instruction "
                                   "TEXT) --start X,Y [--connectivity 8|4]",
                                   kCommon),
                      RunRpcPlan);

}  // namespace
}  // namespace ltlcg::cli
