#include "core/translate/object_ids.h"

#include <algorithm>
#include <unordered_map>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/translate/absl_view.h"

namespace ltlcg::translate {
namespace {

bool IsWordChar(char c) { return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// N if `s` is exactly "object_<N>" with N >= 1, else nullopt.
std::optional<std::size_t> IdNumber(absl::string_view s) {
  constexpr absl::string_view kPrefix = "object_";
  if (s.substr(0, kPrefix.size()) != kPrefix || s.size() == kPrefix.size()) return std::nullopt;
  std::size_t n = 0;
  if (!absl::SimpleAtoi(s.substr(kPrefix.size()), &n) || n == 0) return std::nullopt;
  return n;
}

}  // namespace

std::string ObjectId(std::size_t index) { return absl::StrCat("object_", index + 1); }

std::vector<std::string> UnknownObjectIds(std::string_view text_in, std::size_t num_objects) {
  const absl::string_view text = AbslView(text_in);
  std::vector<std::string> unknown;
  for (std::size_t i = 0; i < text.size();) {
    if (!IsWordChar(text[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && IsWordChar(text[j])) ++j;
    const absl::string_view word = text.substr(i, j - i);
    if (word.substr(0, 7) == "object_") {
      auto n = IdNumber(word);
      if ((!n || *n > num_objects) &&
          std::find(unknown.begin(), unknown.end(), word) == unknown.end()) {
        unknown.emplace_back(word);
      }
    }
    i = j;
  }
  return unknown;
}

ltl::Formula RenamePropositions(const ltl::Formula& f,
                                const std::map<std::string, std::string>& rename) {
  std::unordered_map<std::uint64_t, ltl::Formula> memo;
  // Post-order over the DAG with an explicit stack: formulas from the sandbox are bounded, but
  // the rename must not depend on that.
  std::vector<std::pair<ltl::Formula, bool>> stack{{f, false}};
  while (!stack.empty()) {
    auto [g, expanded] = stack.back();
    stack.pop_back();
    if (memo.count(g.id())) continue;
    if (g.is_ap()) {
      auto it = rename.find(g.ap_name());
      memo.emplace(g.id(), it == rename.end() ? g : ltl::Formula::Ap(it->second));
      continue;
    }
    if (g.num_children() == 0) {
      memo.emplace(g.id(), g);
      continue;
    }
    if (!expanded) {
      stack.push_back({g, true});
      for (const auto& c : g.children()) stack.push_back({c, false});
      continue;
    }
    std::vector<ltl::Formula> children;
    children.reserve(g.num_children());
    for (const auto& c : g.children()) children.push_back(memo.at(c.id()));
    memo.emplace(g.id(), ltl::Formula::Make(g.op(), std::move(children)));
  }
  return memo.at(f.id());
}

absl::StatusOr<ltl::Formula> MapIdsToNames(const ltl::Formula& f,
                                           const std::vector<std::string>& objects) {
  std::map<std::string, std::string> rename;
  std::vector<std::string> bad;
  for (const auto& p : f.Propositions()) {
    if (auto n = IdNumber(p); n && *n <= objects.size()) {
      rename[p] = objects[*n - 1];
    } else if (std::find(objects.begin(), objects.end(), p) == objects.end()) {
      bad.push_back(absl::StrCat("'", p, "'"));
    }
  }
  if (!bad.empty() && objects.empty()) {
    return absl::NotFoundError(absl::StrCat("the formula uses ", absl::StrJoin(bad, ", "),
                                            " but no objects are available"));
  }
  if (!bad.empty()) {
    return absl::NotFoundError(absl::StrCat(
        "the formula uses ", absl::StrJoin(bad, ", "),
        bad.size() == 1 ? ", which is not one of the objects" : ", which are not objects",
        "; use only ap(\"object_1\") .. ap(\"", ObjectId(objects.size() - 1),
        "\") from the object id correspondence"));
  }
  return RenamePropositions(f, rename);
}

}  // namespace ltlcg::translate
