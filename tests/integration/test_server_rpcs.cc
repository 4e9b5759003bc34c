// ltlcg-server, one RPC at a time: every method of PlannerService and every status code the
// contract names, over real gRPC on loopback with the mock LLM behind Translate.
#include <array>
#include <sstream>

#include "google/rpc/status.pb.h"
#include "octomap/ColorOcTree.h"
#include "octomap/OcTree.h"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

class ServerRpcs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    server_ = new Server(*dir_, {.flags = {"--max_map_cells", "5000", "--max_formula_nodes", "50",
                                           "--max_instruction_bytes", "200", "--max_message_bytes",
                                           "1048576", "--max_ray_voxels", "100000"}});
    ASSERT_TRUE(server_->ok());
  }
  static void TearDownTestSuite() {
    delete server_;
    delete dir_;
  }
  pb::PlannerService::Stub& stub() { return server_->stub(); }
  static TempDir* dir_;
  static Server* server_;
};
TempDir* ServerRpcs::dir_ = nullptr;
Server* ServerRpcs::server_ = nullptr;

TEST_F(ServerRpcs, SessionLifecycle) {
  pb::CreateSessionRequest create;
  create.set_name("lab");
  create.set_safety_margin_m(0.25);
  pb::Session s;
  ASSERT_TRUE(stub().CreateSession(Ctx().get(), create, &s).ok());
  EXPECT_EQ(s.session_id().size(), 32u);
  EXPECT_EQ(s.name(), "lab");
  EXPECT_DOUBLE_EQ(s.safety_margin_m(), 0.25);
  EXPECT_FALSE(s.has_map());

  pb::GetSessionRequest get;
  get.set_session_id(s.session_id());
  pb::Session got;
  ASSERT_TRUE(stub().GetSession(Ctx().get(), get, &got).ok());
  EXPECT_EQ(got.session_id(), s.session_id());

  pb::ListSessionsResponse list;
  ASSERT_TRUE(stub().ListSessions(Ctx().get(), {}, &list).ok());
  bool found = false;
  for (const auto& x : list.sessions()) found |= x.session_id() == s.session_id();
  EXPECT_TRUE(found);

  pb::DeleteSessionRequest del;
  del.set_session_id(s.session_id());
  pb::DeleteSessionResponse dr;
  ASSERT_TRUE(stub().DeleteSession(Ctx().get(), del, &dr).ok());
  EXPECT_EQ(stub().GetSession(Ctx().get(), get, &got).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(stub().DeleteSession(Ctx().get(), del, &dr).error_code(), grpc::StatusCode::NOT_FOUND);
  create.set_safety_margin_m(-1);
  EXPECT_EQ(stub().CreateSession(Ctx().get(), create, &s).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(ServerRpcs, UploadMapValidatesAndReportsTheMap) {
  const std::string id = NewRoomSession(stub(), RoomMap());
  pb::GetSessionRequest get;
  get.set_session_id(id);
  pb::Session s;
  ASSERT_TRUE(stub().GetSession(Ctx().get(), get, &s).ok());
  ASSERT_TRUE(s.has_map());
  EXPECT_EQ(s.map().width(), 20);
  EXPECT_EQ(s.map().height(), 10);
  EXPECT_EQ(std::vector<std::string>(s.map().propositions().begin(), s.map().propositions().end()),
            (std::vector<std::string>{"hazard", "goal", "dock"}));
  EXPECT_EQ(s.map().version(), 1);
  EXPECT_EQ(s.map().num_safe_cells(), 18 * 8);
  EXPECT_EQ(s.map().num_safe_components(), 1);  // one room inside the outer wall
  EXPECT_EQ(s.map().largest_component_cells(), 18 * 8);
  EXPECT_EQ(s.map().source(), "grid_json");

  pb::UploadMapRequest up;
  pb::UploadMapResponse resp;
  up.set_session_id(id);
  up.set_grid_json(
      R"({"resolution":1,"width":2,"height":2,"classes":[{"id":0,"name":"free"}],"cells":[0,0,0]})");
  grpc::Status st = stub().UploadMap(Ctx().get(), up, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(st.error_message().find("cells"), std::string::npos) << st.error_message();
  up.set_grid_json("{not json");
  EXPECT_EQ(stub().UploadMap(Ctx().get(), up, &resp).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  // Over --max_map_cells (5000).
  up.set_grid_json(
      R"({"resolution":1,"width":100,"height":100,"classes":[{"id":0,"name":"free"}],"cells":[]})");
  EXPECT_EQ(stub().UploadMap(Ctx().get(), up, &resp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // Nothing changed.
  ASSERT_TRUE(stub().GetSession(Ctx().get(), get, &s).ok());
  EXPECT_EQ(s.map().version(), 1);
  up.clear_grid_json();
  EXPECT_EQ(stub().UploadMap(Ctx().get(), up, &resp).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  up.set_session_id(std::string(32, '0'));
  up.set_grid_json(RoomMap());
  EXPECT_EQ(stub().UploadMap(Ctx().get(), up, &resp).error_code(), grpc::StatusCode::NOT_FOUND);
  // Bigger than --max_message_bytes (1 MiB): refused by gRPC itself.
  up.set_grid_json(std::string(2 << 20, ' ') + RoomMap());
  EXPECT_EQ(stub().UploadMap(Ctx().get(), up, &resp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
}

TEST_F(ServerRpcs, MapInfoReportsTheMarginItsMapWasPreparedWith) {
  // The session's margin is 0; an upload that gives 1 m is inflated by 1 m (one cell here: the
  // 18 x 8 room keeps 16 x 6 safe cells), and MapInfo says so, beside the session's own 0.
  const std::string id = NewRoomSession(stub(), RoomMap());
  pb::UploadMapRequest up;
  up.set_session_id(id);
  up.set_grid_json(RoomMap());
  up.set_safety_margin_m(1.0);
  pb::UploadMapResponse resp;
  grpc::Status st = stub().UploadMap(Ctx().get(), up, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_DOUBLE_EQ(resp.map().safety_margin_m(), 1.0);
  EXPECT_EQ(resp.map().num_safe_cells(), 16 * 6);
  pb::GetSessionRequest get;
  get.set_session_id(id);
  pb::Session s;
  ASSERT_TRUE(stub().GetSession(Ctx().get(), get, &s).ok());
  EXPECT_DOUBLE_EQ(s.safety_margin_m(), 0.0);
  EXPECT_DOUBLE_EQ(s.map().safety_margin_m(), 1.0);
  // Without an override the session's margin applies again.
  up.set_safety_margin_m(0);
  ASSERT_TRUE(stub().UploadMap(Ctx().get(), up, &resp).ok());
  EXPECT_DOUBLE_EQ(resp.map().safety_margin_m(), 0.0);
  EXPECT_EQ(resp.map().num_safe_cells(), 18 * 8);
}

TEST_F(ServerRpcs, UploadMapStreamConcatenatesChunks) {
  pb::Session s;
  ASSERT_TRUE(stub().CreateSession(Ctx().get(), {}, &s).ok());
  const std::string json = RoomMap({});
  pb::UploadMapResponse resp;
  auto ctx = Ctx();
  auto writer = stub().UploadMapStream(ctx.get(), &resp);
  pb::UploadMapChunk chunk;
  chunk.mutable_header()->set_session_id(s.session_id());
  chunk.mutable_header()->set_format(pb::MAP_FORMAT_GRID_JSON);
  chunk.mutable_header()->set_total_bytes(json.size());
  for (std::size_t off = 0; off < json.size(); off += 97) {
    chunk.set_data(json.substr(off, 97));
    ASSERT_TRUE(writer->Write(chunk));
    chunk.clear_header();
  }
  writer->WritesDone();
  grpc::Status st = writer->Finish();
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().width(), 20);
  // No hazard cell, but the class is in the table: a proposition that never holds.
  EXPECT_EQ(
      std::vector<std::string>(resp.map().propositions().begin(), resp.map().propositions().end()),
      (std::vector<std::string>{"hazard", "goal", "dock"}));
  EXPECT_EQ(resp.map().num_safe_cells(), 18 * 8);

  // A truncated stream (announced size not reached) changes nothing.
  auto ctx2 = Ctx();
  auto w2 = stub().UploadMapStream(ctx2.get(), &resp);
  chunk.mutable_header()->set_session_id(s.session_id());
  chunk.mutable_header()->set_total_bytes(json.size());
  chunk.set_data(json.substr(0, 100));
  ASSERT_TRUE(w2->Write(chunk));
  w2->WritesDone();
  EXPECT_EQ(w2->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  pb::GetSessionRequest get;
  get.set_session_id(s.session_id());
  ASSERT_TRUE(stub().GetSession(Ctx().get(), get, &s).ok());
  EXPECT_EQ(s.map().version(), 1);
}

// OctoMap bytes: a 0.5 m tree, one row of voxels at z = 0.75 (inside the default 0.1..2.0 m
// band). In a .bt file (occupancy only) every occupied voxel is NULL, an obstacle; in a .ot
// ColorOcTree a voxel whose colour is in the palette gets that class.
std::string OctomapBytes(bool color) {
  std::stringstream out;
  if (color) {
    octomap::ColorOcTree tree(0.5);
    for (int i = 0; i < 8; ++i)
      tree.updateNode(octomap::point3d(0.25f + 0.5f * i, 0.25f, 0.75f), false);
    tree.updateNode(octomap::point3d(3.75f, 0.25f, 0.75f), true);
    tree.setNodeColor(3.75f, 0.25f, 0.75f, 255, 0, 0);  // the palette's chair
    tree.write(out);
  } else {
    octomap::OcTree tree(0.5);
    for (int i = 0; i < 8; ++i)
      tree.updateNode(octomap::point3d(0.25f + 0.5f * i, 0.25f, 0.75f), false);
    tree.updateNode(octomap::point3d(3.75f, 0.25f, 0.75f), true);
    tree.writeBinary(out);
  }
  return out.str();
}

pb::ProjectionOptions ChairPalette() {
  pb::ProjectionOptions p;
  pb::PaletteEntry* red = p.add_palette();
  red->set_r(255);
  red->set_class_id(3);
  pb::SemanticClass* chair = p.add_classes();
  chair->set_id(3);
  chair->set_name("chair");
  chair->set_radius(0.5);
  return p;
}

TEST_F(ServerRpcs, UploadOctomapBinaryAndColorWithPalette) {
  pb::Session s;
  ASSERT_TRUE(stub().CreateSession(Ctx().get(), {}, &s).ok());
  pb::UploadMapRequest up;
  up.set_session_id(s.session_id());
  pb::UploadMapResponse resp;
  // .bt: occupancy only, so the red voxel is an obstacle without a class.
  up.mutable_octomap()->set_data(OctomapBytes(false));
  up.mutable_octomap()->set_format(pb::MAP_FORMAT_OCTOMAP_BT);
  *up.mutable_octomap()->mutable_projection() = ChairPalette();
  grpc::Status st = stub().UploadMap(Ctx().get(), up, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().source(), "octomap_bt");
  EXPECT_EQ(resp.map().width(), 8);
  EXPECT_EQ(resp.map().height(), 1);
  EXPECT_DOUBLE_EQ(resp.map().resolution(), 0.5);
  EXPECT_EQ(resp.map().num_safe_cells(), 7) << "the occupied voxel is not safe";
  EXPECT_EQ(resp.map().num_safe_components(), 1);  // the voxel is at the row's end
  EXPECT_EQ(resp.map().largest_component_cells(), 7);
  pb::PlanRequest plan;
  plan.set_session_id(s.session_id());
  plan.mutable_start()->mutable_cell()->set_col(0);
  plan.set_formula("F chair");
  pb::PlanResponse pr;
  EXPECT_EQ(stub().Plan(Ctx().get(), plan, &pr).error_code(), grpc::StatusCode::FAILED_PRECONDITION)
      << "no chair in an occupancy-only tree";

  // .ot ColorOcTree with the palette: the red voxel is a chair (radius 0.5 m labels its
  // neighbour), and the plan ends next to it.
  up.mutable_octomap()->set_data(OctomapBytes(true));
  up.mutable_octomap()->set_format(pb::MAP_FORMAT_OCTOMAP_OT);
  st = stub().UploadMap(Ctx().get(), up, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().source(), "octomap_ot");
  EXPECT_EQ(resp.map().version(), 2);
  EXPECT_EQ(
      std::vector<std::string>(resp.map().propositions().begin(), resp.map().propositions().end()),
      std::vector<std::string>{"chair"});
  st = stub().Plan(Ctx().get(), plan, &pr);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(pr.cells(pr.cells_size() - 1).col(), 6);
  EXPECT_DOUBLE_EQ(pr.cost(), 3.0);

  // The same bytes in 100-byte chunks through UploadMapStream.
  const std::string ot = OctomapBytes(true);
  auto ctx = Ctx();
  auto writer = stub().UploadMapStream(ctx.get(), &resp);
  pb::UploadMapChunk chunk;
  chunk.mutable_header()->set_session_id(s.session_id());
  chunk.mutable_header()->set_format(pb::MAP_FORMAT_OCTOMAP_OT);
  *chunk.mutable_header()->mutable_projection() = ChairPalette();
  chunk.mutable_header()->set_total_bytes(ot.size());
  for (std::size_t off = 0; off < ot.size(); off += 100) {
    chunk.set_data(ot.substr(off, 100));
    ASSERT_TRUE(writer->Write(chunk));
    chunk.clear_header();
  }
  writer->WritesDone();
  st = writer->Finish();
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().version(), 3);
  EXPECT_EQ(resp.map().propositions_size(), 1);

  // Garbage bytes and a bad palette colour are INVALID_ARGUMENT; nothing changes.
  up.mutable_octomap()->set_data(
      "# Octomap OcTree binary file\nid OcTree\nsize 9\nres 0.5\ndata\n\x01");
  up.mutable_octomap()->set_format(pb::MAP_FORMAT_OCTOMAP_BT);
  EXPECT_EQ(stub().UploadMap(Ctx().get(), up, &resp).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  up.mutable_octomap()->set_data(ot);
  up.mutable_octomap()->set_format(pb::MAP_FORMAT_OCTOMAP_OT);
  up.mutable_octomap()->mutable_projection()->mutable_palette(0)->set_g(300);
  EXPECT_EQ(stub().UploadMap(Ctx().get(), up, &resp).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  // Over --max_map_cells (5000): a 0.5 m tree projected at 1 cm.
  up.mutable_octomap()->mutable_projection()->mutable_palette(0)->set_g(0);
  up.mutable_octomap()->mutable_projection()->set_resolution(0.01);
  st = stub().UploadMap(Ctx().get(), up, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << st.error_message();
  pb::GetSessionRequest get;
  get.set_session_id(s.session_id());
  ASSERT_TRUE(stub().GetSession(Ctx().get(), get, &s).ok());
  EXPECT_EQ(s.map().version(), 3);
}

TEST_F(ServerRpcs, StreamPointCloudAccumulatesIntoTheSessionOctree) {
  pb::Session s;
  ASSERT_TRUE(stub().CreateSession(Ctx().get(), {}, &s).ok());
  pb::PointCloudOptions options;
  options.set_voxel_size(0.5);
  for (auto [id, name] : {std::pair{5, "box"}, std::pair{6, "crate"}}) {
    pb::SemanticClass* c = options.mutable_projection()->add_classes();
    c->set_id(id);
    c->set_name(name);
    c->set_radius(0.5);
  }
  // Stream 1: looking east along y = 0.25; the rays carve free space up to the box at x = 3.
  pb::UploadMapResponse resp;
  grpc::Status st =
      StreamScans(stub(), s.session_id(), &options,
                  {Scan(0.25, 0.25, {{3.25, 0.25, 5}}), Scan(0.25, 0.25, {{3.3, 0.3, 5}})}, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().source(), "point_cloud");
  EXPECT_EQ(resp.map().width(), 7);
  EXPECT_EQ(resp.map().height(), 1);
  pb::PlanRequest plan;
  plan.set_session_id(s.session_id());
  plan.mutable_start()->mutable_cell()->set_col(0);
  plan.set_formula("F box");
  pb::PlanResponse pr;
  st = stub().Plan(Ctx().get(), plan, &pr);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(pr.cells(pr.cells_size() - 1).col(), 5);

  // Stream 2 (no options: the session's octree and classes): looking north along x = 0.25 to
  // a crate at y = 3. The map now holds both streams: 7 x 7, the box still there.
  st = StreamScans(stub(), s.session_id(), nullptr, {Scan(0.25, 0.25, {{0.25, 3.25, 6}})}, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().width(), 7);
  EXPECT_EQ(resp.map().height(), 7);
  EXPECT_EQ(resp.map().version(), 2);
  plan.set_formula("F box & F crate");
  st = stub().Plan(Ctx().get(), plan, &pr);
  ASSERT_TRUE(st.ok()) << st.error_message();
  // The box is at (6, 0), the crate at (0, 6); a radius of 0.5 m labels their neighbours.
  bool near_box = false, near_crate = false;
  for (const auto& c : pr.cells()) {
    near_box |= c.col() >= 5 && c.row() <= 1;
    near_crate |= c.col() <= 1 && c.row() >= 5;
  }
  EXPECT_TRUE(near_box && near_crate);

  // A stream with one bad scan (unknown class 99) changes nothing: neither the map nor the
  // octree (the next good stream still sees both earlier streams).
  st =
      StreamScans(stub(), s.session_id(), nullptr,
                  {Scan(0.25, 0.25, {{2.25, 2.25, 5}}), Scan(0.25, 0.25, {{1.0, 1.0, 99}})}, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << st.error_message();
  pb::GetSessionRequest get;
  get.set_session_id(s.session_id());
  pb::Session now;
  ASSERT_TRUE(stub().GetSession(Ctx().get(), get, &now).ok());
  EXPECT_EQ(now.map().version(), 2);
  // A different voxel size needs reset.
  pb::PointCloudOptions coarse;
  coarse.set_voxel_size(1.0);
  st = StreamScans(stub(), s.session_id(), &coarse, {Scan(0.25, 0.25, {{3.25, 0.25, 5}})}, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(st.error_message().find("reset"), std::string::npos) << st.error_message();
  // reset: a new octree with only this stream (east ray only: 7 x 1 again).
  options.set_reset(true);
  st = StreamScans(stub(), s.session_id(), &options, {Scan(0.25, 0.25, {{3.25, 0.25, 5}})}, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().height(), 1);
  EXPECT_EQ(resp.map().version(), 3);
  // A grid JSON upload replaces the map and drops the octree: the next stream starts anew
  // with its own options.
  pb::UploadMapRequest up;
  up.set_session_id(s.session_id());
  up.set_grid_json(RoomMap());
  ASSERT_TRUE(stub().UploadMap(Ctx().get(), up, &resp).ok());
  options.set_reset(false);
  st = StreamScans(stub(), s.session_id(), &options, {Scan(0.25, 0.25, {{0.25, 3.25, 6}})}, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().width(), 1);
  EXPECT_EQ(resp.map().height(), 7);
  // Errors: no points, unknown session, over --max_map_cells (a 1 cm projection).
  EXPECT_EQ(StreamScans(stub(), s.session_id(), nullptr, {}, &resp).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(StreamScans(stub(), std::string(32, 'a'), &options,
                        {Scan(0.25, 0.25, {{3.25, 0.25, 5}})}, &resp)
                .error_code(),
            grpc::StatusCode::NOT_FOUND);
  pb::PointCloudOptions fine = options;
  fine.mutable_projection()->set_resolution(0.01);
  st = StreamScans(stub(), s.session_id(), &fine, {Scan(0.25, 0.25, {{3.25, 3.25, 5}})}, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << st.error_message();
  // Over --max_ray_voxels (100000): two scans of 30 rays of 40 m at 1 cm voxels, about 4000
  // voxel steps each, refused before any ray is cast.
  pb::PointCloudOptions tiny_voxels = options;
  tiny_voxels.set_reset(true);
  tiny_voxels.set_voxel_size(0.01);
  std::vector<std::array<double, 3>> far(30, {40.25, 0.25, 5});
  st = StreamScans(stub(), s.session_id(), &tiny_voxels,
                   {Scan(0.25, 0.25, far), Scan(0.25, 0.25, far)}, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << st.error_message();
  EXPECT_NE(st.error_message().find("--max_ray_voxels"), std::string::npos) << st.error_message();
}

TEST_F(ServerRpcs, PlanAFormula) {
  const std::string id = NewRoomSession(stub(), RoomMap());
  pb::PlanRequest req;
  req.set_session_id(id);
  req.set_formula("F goal & G !hazard");
  req.mutable_start()->mutable_position()->set_x(2.5);
  req.mutable_start()->mutable_position()->set_y(2.5);
  pb::PlanResponse resp;
  grpc::Status st = stub().Plan(Ctx().get(), req, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  ASSERT_GE(resp.cells_size(), 2);
  EXPECT_EQ(resp.cells(0).col(), 2);
  EXPECT_EQ(resp.cells(0).row(), 2);
  EXPECT_EQ(resp.cells(resp.cells_size() - 1).col(), 17);
  EXPECT_EQ(resp.cells(resp.cells_size() - 1).row(), 5);
  for (const auto& c : resp.cells()) {
    EXPECT_FALSE(c.col() == 10 && c.row() >= 4 && c.row() <= 6) << "crossed the hazard";
  }
  EXPECT_GT(resp.cost(), 15.0);
  EXPECT_GT(resp.expanded(), 0);
  EXPECT_GE(resp.automaton_states(), 2);
  EXPECT_EQ(resp.states_size(), resp.cells_size());
  EXPECT_GE(resp.waypoints_size(), 2);
  EXPECT_EQ(resp.formula(), "F goal & G !hazard");

  // The same from a cell start, 4-connected: never cheaper than 8-connected.
  req.mutable_start()->mutable_cell()->set_col(2);
  req.mutable_start()->mutable_cell()->set_row(2);
  req.mutable_options()->set_connectivity(pb::CONNECTIVITY_4);
  pb::PlanResponse four;
  ASSERT_TRUE(stub().Plan(Ctx().get(), req, &four).ok());
  EXPECT_GE(four.cost(), resp.cost());
}

TEST_F(ServerRpcs, PlanErrors) {
  const std::string id = NewRoomSession(stub(), RoomMap());
  pb::PlanRequest req;
  req.set_session_id(id);
  req.mutable_start()->mutable_cell()->set_col(2);
  req.mutable_start()->mutable_cell()->set_row(2);
  pb::PlanResponse resp;

  req.set_formula("F (goal");
  grpc::Status st = stub().Plan(Ctx().get(), req, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(st.error_message().find("column"), std::string::npos) << st.error_message();

  // Infeasible: the diagnosis is in the message and in the details.
  req.set_formula("F tv");
  st = stub().Plan(Ctx().get(), req, &resp);
  ASSERT_EQ(st.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(st.error_message().find("tv"), std::string::npos) << st.error_message();
  google::rpc::Status rich;
  ASSERT_TRUE(rich.ParseFromString(st.error_details()));
  ASSERT_EQ(rich.details_size(), 1);
  pb::PlanDiagnosis diag;
  ASSERT_TRUE(rich.details(0).UnpackTo(&diag));
  EXPECT_NE(diag.diagnosis().find("tv"), std::string::npos);
  EXPECT_EQ(diag.formula(), "F tv");

  req.set_formula("F goal & G !goal");
  EXPECT_EQ(stub().Plan(Ctx().get(), req, &resp).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);

  // Over --max_formula_nodes (50).
  std::string big = "goal";
  for (int i = 0; i < 40; ++i) big = "F(" + big + " & dock)";
  req.set_formula(big);
  EXPECT_EQ(stub().Plan(Ctx().get(), req, &resp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);

  req.set_formula("F goal");
  req.mutable_start()->mutable_cell()->set_col(200);
  EXPECT_EQ(stub().Plan(Ctx().get(), req, &resp).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  req.clear_start();
  EXPECT_EQ(stub().Plan(Ctx().get(), req, &resp).error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  pb::Session empty;
  ASSERT_TRUE(stub().CreateSession(Ctx().get(), {}, &empty).ok());
  req.set_session_id(empty.session_id());
  req.mutable_start()->mutable_cell()->set_col(2);
  EXPECT_EQ(stub().Plan(Ctx().get(), req, &resp).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  req.set_session_id("nope");
  EXPECT_EQ(stub().Plan(Ctx().get(), req, &resp).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(ServerRpcs, TranslateThroughTheMockLlm) {
  const std::string id = NewRoomSession(stub(), RoomMap());
  pb::TranslateRequest req;
  req.set_session_id(id);
  req.set_instruction("Go to the goal.");
  pb::TranslateResponse resp;
  grpc::Status st = stub().Translate(Ctx().get(), req, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.status(), pb::TRANSLATION_STATUS_OK) << resp.message();
  EXPECT_EQ(resp.formula(), "F goal");
  EXPECT_EQ(resp.formula_lbt(), "F goal");
  EXPECT_EQ(resp.rephrased(), "Go to object_2.");
  EXPECT_EQ(resp.object_ids().at("goal"), "object_2");
  EXPECT_EQ(resp.attempts_size(), 1);
  EXPECT_NE(resp.code().find("ltl_eventually"), std::string::npos);
  EXPECT_EQ(resp.model(), "mock");
  EXPECT_GT(resp.prompt_tokens() + resp.completion_tokens(), 0);

  // Without a session: the objects in their order.
  pb::TranslateRequest plain;
  plain.set_instruction("Go to the goal.");
  for (const char* o : {"hazard", "goal", "dock"}) plain.add_objects(o);
  ASSERT_TRUE(stub().Translate(Ctx().get(), plain, &resp).ok());
  EXPECT_EQ(resp.formula(), "F goal");

  // Plan with the instruction.
  pb::PlanRequest p;
  p.set_session_id(id);
  p.set_instruction("Go to the goal.");
  p.mutable_start()->mutable_cell()->set_col(2);
  p.mutable_start()->mutable_cell()->set_row(2);
  pb::PlanResponse pr;
  st = stub().Plan(Ctx().get(), p, &pr);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(pr.formula(), "F goal");
  EXPECT_EQ(pr.translation().status(), pb::TRANSLATION_STATUS_OK);
  EXPECT_EQ(pr.cells(pr.cells_size() - 1).col(), 17);

  // The plan of an instruction (its feasibility check's, reused) is the plan of its formula,
  // with the options' connectivity.
  for (pb::Connectivity conn : {pb::CONNECTIVITY_8, pb::CONNECTIVITY_4}) {
    p.mutable_options()->set_connectivity(conn);
    pb::PlanRequest f = p;
    f.set_formula("F goal");
    pb::PlanResponse by_instruction, by_formula;
    ASSERT_TRUE(stub().Plan(Ctx().get(), p, &by_instruction).ok());
    ASSERT_TRUE(stub().Plan(Ctx().get(), f, &by_formula).ok());
    EXPECT_EQ(by_instruction.cost(), by_formula.cost()) << conn;
    ASSERT_EQ(by_instruction.cells_size(), by_formula.cells_size()) << conn;
    for (int i = 0; i < by_formula.cells_size(); ++i) {
      EXPECT_EQ(by_instruction.cells(i).col(), by_formula.cells(i).col()) << conn << " " << i;
      EXPECT_EQ(by_instruction.cells(i).row(), by_formula.cells(i).row()) << conn << " " << i;
    }
    EXPECT_EQ(by_instruction.expanded(), by_formula.expanded()) << conn;
    if (conn == pb::CONNECTIVITY_4) {
      EXPECT_GT(by_formula.cost(), pr.cost());  // no diagonals
    }
  }
}

TEST_F(ServerRpcs, TranslateErrors) {
  pb::TranslateRequest req;
  pb::TranslateResponse resp;
  req.set_instruction("Go to the goal.");
  EXPECT_EQ(stub().Translate(Ctx().get(), req, &resp).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT)
      << "neither session nor objects";
  req.add_objects("goal");
  req.set_instruction(std::string(300, 'a'));
  EXPECT_EQ(stub().Translate(Ctx().get(), req, &resp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // The LLM answers 500 on every attempt: UNAVAILABLE.
  req.set_instruction("Break the LLM.");
  grpc::Status st = stub().Translate(Ctx().get(), req, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::UNAVAILABLE) << st.error_message();
  // The deadline reaches the LLM call: the slow reply (3 s) is cut at 500 ms.
  req.set_instruction("Slowly go to the goal.");
  const auto t0 = std::chrono::steady_clock::now();
  st = stub().Translate(Ctx(500ms).get(), req, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << st.error_message();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2500ms);
  req.set_session_id("unknown");
  req.set_instruction("Go to the goal.");
  EXPECT_EQ(stub().Translate(Ctx().get(), req, &resp).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST(ServerWithoutLlm, TranslateIsUnavailableButPlanWorks) {
  TempDir dir;
  Server server(dir, {.with_llm = false});
  ASSERT_TRUE(server.ok());
  pb::TranslateRequest req;
  req.add_objects("goal");
  req.set_instruction("Go to the goal.");
  pb::TranslateResponse resp;
  grpc::Status st = server.stub().Translate(Ctx().get(), req, &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_NE(st.error_message().find("--llm_url"), std::string::npos) << st.error_message();
  const std::string id = NewRoomSession(server.stub(), RoomMap());
  pb::PlanRequest p;
  p.set_session_id(id);
  p.set_formula("F dock");
  p.mutable_start()->mutable_cell()->set_col(2);
  p.mutable_start()->mutable_cell()->set_row(2);
  pb::PlanResponse pr;
  EXPECT_TRUE(server.stub().Plan(Ctx().get(), p, &pr).ok());
  EXPECT_DOUBLE_EQ(pr.cost(), 5.0);  // (2,2) -> (2,7): five straight steps
}

TEST(ServerLlmUnreachable, TranslateIsUnavailable) {
  TempDir dir;
  auto port = testing::PickFreePort();  // nothing listens there
  ASSERT_TRUE(port.ok());
  Server server(dir, {.with_llm = false,
                      .flags = {"--llm_url", absl::StrCat("http://127.0.0.1:", *port, "/v1")}});
  ASSERT_TRUE(server.ok());
  pb::TranslateRequest req;
  req.add_objects("goal");
  req.set_instruction("Go to the goal.");
  pb::TranslateResponse resp;
  EXPECT_EQ(server.stub().Translate(Ctx().get(), req, &resp).error_code(),
            grpc::StatusCode::UNAVAILABLE);
}

TEST(ServerAuth, BearerTokenOnEveryCallButHealth) {
  TempDir dir;
  Server server(dir, {.with_llm = false, .auth_token = "s3cret-token"});
  ASSERT_TRUE(server.ok());
  pb::ListSessionsResponse list;
  EXPECT_EQ(server.stub().ListSessions(Ctx().get(), {}, &list).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(server.stub().ListSessions(Ctx(5s, "wrong").get(), {}, &list).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(server.stub().ListSessions(Ctx(5s, "s3cret-token").get(), {}, &list).ok());
  const std::string id = NewRoomSession(server.stub(), RoomMap(), "s3cret-token");
  EXPECT_FALSE(id.empty());
  // Streams too.
  auto ctx = Ctx();
  auto stream = server.stub().Execute(ctx.get());
  pb::ExecuteRequest start;
  start.mutable_start()->set_session_id(id);
  stream->Write(start);
  stream->WritesDone();
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

TEST(ServerEnvironment, VariablesOverrideDefaultsAndFlagsWin) {
  TempDir dir;
  // $LTLCG_MAX_SESSIONS=1 applies; the explicit --max_map_cells flag beats its variable.
  Server server(dir, {.with_llm = false,
                      .flags = {"--max_map_cells", "100000"},
                      .env = {{"LTLCG_MAX_SESSIONS", "1"}, {"LTLCG_MAX_MAP_CELLS", "10"}}});
  ASSERT_TRUE(server.ok());
  pb::Session s, second;
  ASSERT_TRUE(server.stub().CreateSession(Ctx().get(), {}, &s).ok());
  EXPECT_EQ(server.stub().CreateSession(Ctx().get(), {}, &second).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  pb::UploadMapRequest up;
  up.set_session_id(s.session_id());
  up.set_grid_json(RoomMap());
  pb::UploadMapResponse resp;
  EXPECT_TRUE(server.stub().UploadMap(Ctx().get(), up, &resp).ok());
}

}  // namespace
}  // namespace ltlcg::server_test
