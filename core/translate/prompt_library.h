// The prompt set: templates and per-domain worked examples loaded from a directory (prompts/
// of the repository by default) once at start-up, so a prompt change needs no rebuild.
//
// Layout of the directory (see prompts/ for the real set):
//   object_identification.txt   {examples} {object_ids} {instruction} {previous_answer}
//                               {failure_reason}   (paper Code IV.1)
//   codegen.txt                 {style} {domain_notes} {examples} {instruction}
//                               {previous_answer} {failure_reason}   (Code IV.2, IV.4, IV.5)
//   direct.txt                  {domain_notes} {examples} {object_ids} {instruction}
//                               {previous_answer} {failure_reason}   (the NL2LTL baseline)
//   previous_answer.txt {answer}, failure_reason.txt {reason}: the retry notes put into the
//                               {previous_answer} and {failure_reason} slots on a retry
//   style_full.txt, style_no_explanation.txt, style_no_comment.txt: the {style} rules
//   examples/<domain>/object_identification.txt  object id examples (plain text)
//   examples/<domain>/codegen.py  worked examples `def example_N():` with a docstring
//                               instruction, written once in full form (example_variant.h)
//   examples/<domain>/notes.txt   the domain's conventions ({domain_notes})
//   examples/<domain>/objects.txt optional: the domain's fixed propositions, one a line
//                               (object_1 is the first line), for the data-set domains
//
// Everything is checked when loading: every template's placeholders (unknown or missing ->
// error), and every worked example is run in the sandbox in all three variants, which must
// give the same formula; the formula of each example is what the direct-mode examples show.
// A prompt set that loads therefore never fails at request time.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"
#include "core/translate/modes.h"
#include "core/translate/prompt_template.h"

namespace ltlcg::translate {

inline constexpr std::string_view kDefaultDomain = "indoor";

struct PromptExample {
  std::string instruction;  // the docstring: an instruction over object ids
  std::string code;         // full form, as written in codegen.py
  ltl::Formula formula;     // what the code returns (checked in the sandbox at load time)
};

struct PromptDomain {
  std::string name;
  std::string object_examples;
  std::string notes;
  std::vector<PromptExample> examples;
  std::vector<std::string> objects;  // empty unless examples/<domain>/objects.txt exists
  // The rendered {examples} blocks, built once: codegen per variant, and direct mode.
  std::array<std::string, 3> codegen_examples;
  std::string direct_examples;
};

// What a retry carries back to the LLM; both empty on a first attempt.
struct RetryNote {
  std::string previous_answer;
  std::string failure_reason;
};

class PromptLibrary {
 public:
  // Reads `dir` (layout above). Errors name the file and what is wrong.
  static absl::StatusOr<std::shared_ptr<const PromptLibrary>> LoadDir(const std::string& dir);
  // The same from memory: relative path ("codegen.txt", "examples/indoor/codegen.py") ->
  // content. Used by LoadDir, tests and benchmarks.
  static absl::StatusOr<std::shared_ptr<const PromptLibrary>> FromFiles(
      const std::map<std::string, std::string>& files, std::string origin = "<memory>");

  // Hash of every file's path and content (16 hex digits): part of the translation cache key
  // and of every report, so results say which prompts produced them.
  const std::string& version() const { return version_; }
  const std::string& origin() const { return origin_; }
  std::vector<std::string> DomainNames() const;
  absl::StatusOr<const PromptDomain*> Domain(std::string_view name) const;

  std::string ObjectIdentification(const PromptDomain& domain, std::string_view object_ids,
                                   std::string_view instruction, const RetryNote& retry) const;
  std::string Codegen(const PromptDomain& domain, PromptVariant variant,
                      std::string_view instruction, const RetryNote& retry) const;
  std::string Direct(const PromptDomain& domain, std::string_view object_ids,
                     std::string_view instruction, const RetryNote& retry) const;

 private:
  PromptLibrary() = default;
  std::map<std::string, std::string, std::less<>> RetryValues(const RetryNote& retry,
                                                              bool indent) const;

  std::string version_, origin_;
  std::vector<PromptTemplate> templates_;  // indexed by the kTemplate* constants of the .cc
  std::array<std::string, 3> styles_;
  std::map<std::string, PromptDomain, std::less<>> domains_;
};

// The object id correspondence as the prompts show it: one line `'object_1' : 'chair'` per
// name, object_N being names[N-1].
std::string FormatObjectIds(const std::vector<std::string>& names);

// The default prompt directory: $LTLCG_PROMPT_DIR if set, else the first of
// <exe>/../prompts, <exe>/../../prompts, <exe>/../share/ltlcodegen/prompts and the source
// tree's prompts/ that holds a codegen.txt.
absl::StatusOr<std::string> FindPromptDir();

}  // namespace ltlcg::translate
