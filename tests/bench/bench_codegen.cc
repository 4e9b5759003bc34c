// The sandbox on a typical reply: a 40-line answer in the paper's style (prose, a fenced
// block, imports, a helper with a loop, a comprehension, explanation comments, a docstring).
// Measures extraction alone, and extraction + lexing + parsing + running question() (what
// the translation loop pays per LLM reply). Target: far under 1 ms.
#include <string>

#include "benchmark/benchmark.h"
#include "core/codegen/extract.h"
#include "core/codegen/sandbox.h"

namespace {

const std::string& TypicalReply() {
  static const std::string* reply =
      new std::string(R"(Here is the implementation of question() for the instruction.

```python
from ltl_operators import ap # ap(obj)
from ltl_operators import ltl_and, ltl_or, ltl_not, ltl_until, ltl_eventually, ltl_always, ltl_imply

def visit_in_order(props):
    # F(p1 & F(p2 & ... F pn)): each object after the previous one
    formula = None
    for p in reversed(props):
        formula = ltl_eventually(p if formula is None else ltl_and(p, formula))
    return formula

def question():
    """
    Go to the backpack, then the umbrella, then the microwave; never pass by a chair,
    and do not reach the umbrella before the backpack.
    """
    # explanation of the instruction:
    # the three objects are visited in the given order (object_1, object_2, object_3);
    # object_2 must not be reached before object_1, and object_4 (chair) is avoided
    # for the whole task.
    # create atomic propositions for objects
    objects = [f"object_{i}" for i in range(1, 4)]
    props = [ap(o) for o in objects]     # reach(object_1..3)
    chair = ap("object_4")               # the chair
    # describe the constraints in the instruction
    sequence = visit_in_order(props)     # backpack, umbrella, microwave
    order = ltl_until(ltl_not(props[1]), props[0])  # no umbrella before backpack
    avoid = ltl_always(ltl_not(chair))   # never pass by a chair
    constraints = [sequence, order]
    if len(objects) > 2:
        constraints.append(avoid)
    result = ltl_and(*constraints)
    return result
```

The formula visits the objects in order while avoiding the chair.
)");
  return *reply;
}

void BM_ExtractCode(benchmark::State& state) {
  for (auto _ : state) {
    auto code = ltlcg::codegen::ExtractCode(TypicalReply());
    benchmark::DoNotOptimize(code);
  }
}
BENCHMARK(BM_ExtractCode);

void BM_RunGeneratedCode(benchmark::State& state) {
  if (!ltlcg::codegen::RunGeneratedCode(TypicalReply()).ok()) {
    state.SkipWithError("the typical reply does not run");
    return;
  }
  for (auto _ : state) {
    auto out = ltlcg::codegen::RunGeneratedCode(TypicalReply());
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_RunGeneratedCode);

}  // namespace
