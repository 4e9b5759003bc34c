// Object ids: the LLM sees objects as `object_1`, `object_2`, ... (the paper's object
// identification step), so the names of a map never have to be valid Python or LTL words and
// ids are unambiguous. These helpers check what the LLM wrote against the list and map ids
// back to names.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"

namespace ltlcg::translate {

// "object_<N>" for N = index + 1.
std::string ObjectId(std::size_t index);

// The ids `object_<N>` mentioned in `text` (word-delimited), in first-occurrence order, that
// are not object_1 .. object_<num_objects>. O(length of text).
std::vector<std::string> UnknownObjectIds(std::string_view text, std::size_t num_objects);

// Maps every proposition of `f` to an object name: `object_<N>` to objects[N-1], and a
// proposition that already is one of the names to itself (LLMs sometimes write names).
// Anything else is NotFound, the message listing the offending propositions and what is
// allowed, in words the LLM can act on. O(formula size).
absl::StatusOr<ltl::Formula> MapIdsToNames(const ltl::Formula& f,
                                           const std::vector<std::string>& objects);

// Renames propositions by `rename` (propositions not in it stay). O(formula DAG size).
ltl::Formula RenamePropositions(const ltl::Formula& f,
                                const std::map<std::string, std::string>& rename);

}  // namespace ltlcg::translate
