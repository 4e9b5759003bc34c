#include "core/llm/backend.h"

namespace ltlcg::llm {

// Out of line so the vtable has one home.
LlmBackend::~LlmBackend() = default;

}  // namespace ltlcg::llm
