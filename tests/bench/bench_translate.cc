// Translation overhead outside the LLM call: prompt rendering, code extraction and the
// sandbox, the object and satisfiability checks, with a scripted backend that answers
// instantly (so the figure is the pipeline's own cost). Target: well under 5 ms per
// instruction. Run: build/bin/bench_translate
#include <benchmark/benchmark.h>

#include "absl/strings/str_cat.h"
#include "core/codegen/sandbox.h"
#include "core/llm/scripted_backend.h"
#include "core/translate/translator.h"

namespace ltlcg::translate {
namespace {

constexpr char kReply[] = R"(Here is the code:
```python
def question():
    """
    Go to object_2, then object_3, then object_6, and avoid object_1.
    """
    # explanation of the instruction:
    # three visits in order, none before its predecessor; object_1 is avoided.
    objs = [ap("object_2"), ap("object_3"), ap("object_6")]  # the visits
    task = ltl_eventually(objs[-1])  # the last visit
    for o in reversed(objs[:-1]):  # wrap the earlier ones around it
        task = ltl_eventually(ltl_and(o, task))
    constraints = [task]
    for i in range(len(objs) - 1):
        constraints.append(ltl_until(ltl_not(objs[i + 1]), objs[i]))  # order kept
    constraints.append(ltl_always(ltl_not(ap("object_1"))))  # never object_1
    result = constraints[0]
    for c in constraints[1:]:
        result = ltl_and(result, c)
    return result
```
)";

std::shared_ptr<const PromptLibrary> Prompts() {
  // The repository's prompts/, found next to build/bin (FindPromptDir).
  static auto lib = *PromptLibrary::LoadDir(*FindPromptDir());
  return lib;
}

const std::vector<std::string> kObjects = {"chair", "table", "tv", "sofa", "kitchen", "door"};

void BM_TranslateOverhead(benchmark::State& state) {
  auto backend = std::make_shared<llm::ScriptedBackend>();
  backend->SetResponder([](const llm::ChatRequest& r) -> absl::StatusOr<std::string> {
    if (r.messages.back().content.find("Output text:") != std::string::npos) {
      return std::string("Go to object_2, then object_3, then object_6, and avoid object_1.");
    }
    return std::string(kReply);
  });
  TranslatorOptions opts;
  opts.cache_capacity = 0;  // measure the pipeline, not the cache
  Translator t(backend, Prompts(), opts);
  TranslateRequest req;
  req.objects = kObjects;
  req.instruction = "Go to the table, then the tv, then the door, and avoid the chairs.";
  for (auto _ : state) {
    auto r = t.Translate(req);
    if (!r.ok() || r->status != TranslationStatus::kOk) {
      state.SkipWithError("translation failed");
      break;
    }
    benchmark::DoNotOptimize(r->formula_spot);
  }
  state.SetLabel("2 LLM calls, answered instantly");
}
BENCHMARK(BM_TranslateOverhead)->Unit(benchmark::kMicrosecond);

void BM_RenderCodegenPrompt(benchmark::State& state) {
  auto lib = Prompts();
  const PromptDomain* d = *lib->Domain("indoor");
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        lib->Codegen(*d, PromptVariant::kFull, "Go to object_2, then object_3.", {}));
  }
}
BENCHMARK(BM_RenderCodegenPrompt)->Unit(benchmark::kMicrosecond);

void BM_SandboxRun(benchmark::State& state) {
  for (auto _ : state) {
    auto r = codegen::RunGeneratedCode(kReply);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_SandboxRun)->Unit(benchmark::kMicrosecond);

void BM_LoadPromptSet(benchmark::State& state) {
  for (auto _ : state) {
    auto lib = PromptLibrary::LoadDir(Prompts()->origin());
    benchmark::DoNotOptimize(lib);
  }
  state.SetLabel("all domains, every example run in 3 variants");
}
BENCHMARK(BM_LoadPromptSet)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ltlcg::translate
