// Finding the code in an LLM reply.
//
// Computes the Python source to run from a raw chat reply: the contents of the fenced code
// blocks (``` or ~~~, with a python/py or empty info string, or any block holding
// `def question`) that contain a `def` or an import, joined in reply order (a later
// `def question` wins, as it would in Python); without such a block, the runs of unfenced
// lines that start at a column-0 `def`, `import`, `from ... import` or `prefix =` line and
// continue while lines are indented, blank, inside brackets or a triple-quoted string, or
// look like top-level Python. Prose before, between and after is dropped; reasoning in
// <think>...</think> is dropped; a common indentation is removed; CRLF becomes LF. Comments,
// docstrings and import lines are kept, so line numbers in later errors are those of the
// returned code (the interpreter checks the imports). O(|reply|).
//
// Error: "no function 'question' found in the reply" when there is no code at all.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace ltlcg::codegen {

absl::StatusOr<std::string> ExtractCode(std::string_view reply);

}  // namespace ltlcg::codegen
