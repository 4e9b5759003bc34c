// A client with no .proto at hand, as grpcurl is: it speaks the reflection protocol with
// hand-encoded messages, rebuilds the service descriptors from what the server returns, and
// calls methods with JSON bodies through the generic stub. Health (grpc.health.v1) must be
// visible to reflection and answer without authentication.
#include <algorithm>

#include "google/protobuf/descriptor.h"
#include "google/protobuf/descriptor.pb.h"
#include "google/protobuf/dynamic_message.h"
#include "google/protobuf/io/coded_stream.h"
#include "google/protobuf/io/zero_copy_stream_impl_lite.h"
#include "google/protobuf/unknown_field_set.h"
#include "google/protobuf/util/json_util.h"
#include "grpcpp/generic/generic_stub.h"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

namespace gp = google::protobuf;

std::string ToBytes(const grpc::ByteBuffer& buffer) {
  std::vector<grpc::Slice> slices;
  if (!buffer.Dump(&slices).ok()) return "";
  std::string out;
  for (const auto& s : slices) out.append(reinterpret_cast<const char*>(s.begin()), s.size());
  return out;
}

grpc::ByteBuffer FromBytes(const std::string& bytes) {
  grpc::Slice slice(bytes);
  return grpc::ByteBuffer(&slice, 1);
}

// One length-delimited field.
std::string Field(int number, const std::string& value) {
  std::string out;
  gp::io::StringOutputStream raw(&out);
  gp::io::CodedOutputStream coded(&raw);
  coded.WriteTag(static_cast<std::uint32_t>(number << 3 | 2));
  coded.WriteVarint32(static_cast<std::uint32_t>(value.size()));
  coded.WriteString(value);
  coded.Trim();
  return out;
}

// Blocks on the completion queue for `tag`.
bool Await(grpc::CompletionQueue& cq, void* tag) {
  void* got = nullptr;
  bool ok = false;
  if (!cq.Next(&got, &ok)) return false;
  EXPECT_EQ(got, tag);
  return ok;
}

// grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo, one request per call.
class ReflectionClient {
 public:
  explicit ReflectionClient(std::shared_ptr<grpc::Channel> channel) : stub_(channel) {}

  // Sends ServerReflectionRequest{field = value}; decodes the response into `fields`.
  void Ask(int field, const std::string& value, gp::UnknownFieldSet* fields) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + 10s);
    grpc::CompletionQueue cq;
    auto call = stub_.PrepareCall(
        &ctx, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
    call->StartCall(reinterpret_cast<void*>(1));
    EXPECT_TRUE(Await(cq, reinterpret_cast<void*>(1)));
    call->Write(FromBytes(Field(field, value)), reinterpret_cast<void*>(2));
    EXPECT_TRUE(Await(cq, reinterpret_cast<void*>(2)));
    grpc::ByteBuffer reply;
    call->Read(&reply, reinterpret_cast<void*>(3));
    EXPECT_TRUE(Await(cq, reinterpret_cast<void*>(3)));
    call->WritesDone(reinterpret_cast<void*>(4));
    Await(cq, reinterpret_cast<void*>(4));
    grpc::Status status;
    call->Finish(&status, reinterpret_cast<void*>(5));
    Await(cq, reinterpret_cast<void*>(5));
    EXPECT_TRUE(status.ok()) << status.error_message();
    EXPECT_TRUE(fields->ParseFromString(ToBytes(reply)));
  }

  std::vector<std::string> ListServices() {
    std::vector<std::string> names;
    gp::UnknownFieldSet r;
    Ask(7, "*", &r);
    for (int i = 0; i < r.field_count(); ++i) {
      if (r.field(i).number() != 6) continue;  // list_services_response
      gp::UnknownFieldSet list;
      list.ParseFromString(r.field(i).length_delimited());
      for (int j = 0; j < list.field_count(); ++j) {
        gp::UnknownFieldSet service;
        service.ParseFromString(list.field(j).length_delimited());
        names.push_back(service.field(0).length_delimited());
      }
    }
    return names;
  }

  // file_containing_symbol -> every FileDescriptorProto returned, loaded into `pool`.
  bool LoadSymbol(const std::string& symbol, gp::DescriptorPool* pool) {
    gp::UnknownFieldSet r;
    Ask(4, symbol, &r);
    std::vector<gp::FileDescriptorProto> files;
    for (int i = 0; i < r.field_count(); ++i) {
      if (r.field(i).number() != 4) continue;  // file_descriptor_response
      gp::UnknownFieldSet fd;
      fd.ParseFromString(r.field(i).length_delimited());
      for (int j = 0; j < fd.field_count(); ++j) {
        gp::FileDescriptorProto file;
        if (file.ParseFromString(fd.field(j).length_delimited())) files.push_back(file);
      }
    }
    // Dependencies first: build whatever has all its imports, until nothing is left.
    bool progress = true;
    while (!files.empty() && progress) {
      progress = false;
      for (auto it = files.begin(); it != files.end();) {
        bool ready = true;
        for (const auto& dep : it->dependency()) ready &= pool->FindFileByName(dep) != nullptr;
        if (ready) {
          if (pool->FindFileByName(it->name()) == nullptr && pool->BuildFile(*it) == nullptr) {
            return false;
          }
          it = files.erase(it);
          progress = true;
        } else {
          ++it;
        }
      }
    }
    return files.empty();
  }

 private:
  grpc::GenericStub stub_;
};

// Calls `method` (full name "pkg.Service.Method") with a JSON body; returns the JSON answer.
grpc::Status CallJson(std::shared_ptr<grpc::Channel> channel, const gp::DescriptorPool& pool,
                      const std::string& method, const std::string& json, std::string* out) {
  const gp::MethodDescriptor* m = pool.FindMethodByName(method);
  if (m == nullptr) return grpc::Status(grpc::StatusCode::INTERNAL, "no method " + method);
  gp::DynamicMessageFactory factory(&pool);
  std::unique_ptr<gp::Message> req(factory.GetPrototype(m->input_type())->New());
  std::unique_ptr<gp::Message> resp(factory.GetPrototype(m->output_type())->New());
  if (!gp::util::JsonStringToMessage(json, req.get()).ok()) {
    return grpc::Status(grpc::StatusCode::INTERNAL, "bad JSON");
  }
  grpc::GenericStub stub(channel);
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + 10s);
  grpc::CompletionQueue cq;
  const std::string path = "/" + m->service()->full_name() + "/" + m->name();
  auto call = stub.PrepareUnaryCall(&ctx, path, FromBytes(req->SerializeAsString()), &cq);
  call->StartCall();
  grpc::ByteBuffer reply;
  grpc::Status status;
  call->Finish(&reply, &status, reinterpret_cast<void*>(1));
  Await(cq, reinterpret_cast<void*>(1));
  if (status.ok()) {
    resp->ParseFromString(ToBytes(reply));
    gp::util::JsonPrintOptions opts;
    opts.always_print_primitive_fields = true;
    if (!gp::util::MessageToJsonString(*resp, out, opts).ok()) {
      return grpc::Status(grpc::StatusCode::INTERNAL, "reply does not print as JSON");
    }
  }
  return status;
}

TEST(ServerReflection, ListsDescribesAndCallsWithoutProtoFiles) {
  TempDir dir;
  Server server(dir, {.with_llm = false, .auth_token = "tok"});
  ASSERT_TRUE(server.ok());
  ReflectionClient reflection(server.channel());

  auto services = reflection.ListServices();
  auto has = [&](const std::string& s) {
    return std::find(services.begin(), services.end(), s) != services.end();
  };
  EXPECT_TRUE(has("ltlcodegen.v1.PlannerService"));
  EXPECT_TRUE(has("grpc.health.v1.Health"));
  EXPECT_TRUE(has("grpc.reflection.v1alpha.ServerReflection"));

  gp::DescriptorPool pool;
  ASSERT_TRUE(reflection.LoadSymbol("ltlcodegen.v1.PlannerService", &pool));
  ASSERT_TRUE(reflection.LoadSymbol("grpc.health.v1.Health", &pool));
  const gp::ServiceDescriptor* planner = pool.FindServiceByName("ltlcodegen.v1.PlannerService");
  ASSERT_NE(planner, nullptr);
  std::vector<std::string> methods;
  for (int i = 0; i < planner->method_count(); ++i) methods.push_back(planner->method(i)->name());
  EXPECT_EQ(methods,
            (std::vector<std::string>{"CreateSession", "GetSession", "ListSessions",
                                      "DeleteSession", "UploadMap", "UploadMapStream",
                                      "StreamPointCloud", "Translate", "Plan", "Execute"}));
  EXPECT_TRUE(planner->FindMethodByName("Execute")->client_streaming());
  EXPECT_TRUE(planner->FindMethodByName("Execute")->server_streaming());
  ASSERT_NE(pool.FindMessageTypeByName("ltlcodegen.v1.PlanDiagnosis"), nullptr);

  // Health answers without the token, from the reflected descriptors.
  std::string out;
  grpc::Status st = CallJson(server.channel(), pool, "grpc.health.v1.Health.Check", "{}", &out);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_NE(out.find("\"SERVING\""), std::string::npos) << out;
  st = CallJson(server.channel(), pool, "grpc.health.v1.Health.Check",
                R"({"service":"ltlcodegen.v1.PlannerService"})", &out);
  EXPECT_TRUE(st.ok());
  EXPECT_EQ(
      CallJson(server.channel(), pool, "grpc.health.v1.Health.Check", R"({"service":"nope"})", &out)
          .error_code(),
      grpc::StatusCode::NOT_FOUND);
  // The planner needs the token: a JSON call without it is UNAUTHENTICATED.
  EXPECT_EQ(CallJson(server.channel(), pool, "ltlcodegen.v1.PlannerService.CreateSession",
                     R"({"name":"x"})", &out)
                .error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
}

TEST(ServerReflection, JsonCallsReachThePlanner) {
  TempDir dir;
  Server server(dir, {.with_llm = false});
  ASSERT_TRUE(server.ok());
  ReflectionClient reflection(server.channel());
  gp::DescriptorPool pool;
  ASSERT_TRUE(reflection.LoadSymbol("ltlcodegen.v1.PlannerService", &pool));
  std::string out;
  grpc::Status st = CallJson(server.channel(), pool, "ltlcodegen.v1.PlannerService.CreateSession",
                             R"({"name":"from-json","safetyMarginM":0})", &out);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_NE(out.find("\"name\":\"from-json\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"sessionId\""), std::string::npos) << out;
}

}  // namespace
}  // namespace ltlcg::server_test
