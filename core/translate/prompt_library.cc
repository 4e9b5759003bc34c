#include "core/translate/prompt_library.h"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "core/codegen/sandbox.h"
#include "core/ltl/printer.h"
#include "core/translate/absl_view.h"
#include "core/translate/example_variant.h"

#ifndef LTLCG_SOURCE_PROMPT_DIR
#define LTLCG_SOURCE_PROMPT_DIR ""
#endif

namespace ltlcg::translate {
namespace {

namespace fs = std::filesystem;

enum TemplateIndex {
  kObjectIdentification,
  kCodegen,
  kDirect,
  kPreviousAnswer,
  kFailureReason,
  kNumTemplates
};

struct TemplateSpec {
  const char* file;
  std::set<std::string> placeholders;
};

const std::array<TemplateSpec, kNumTemplates>& TemplateSpecs() {
  static const auto* specs = new std::array<TemplateSpec, kNumTemplates>{{
      {"object_identification.txt",
       {"examples", "object_ids", "instruction", "previous_answer", "failure_reason"}},
      {"codegen.txt",
       {"style", "domain_notes", "examples", "instruction", "previous_answer", "failure_reason"}},
      {"direct.txt",
       {"domain_notes", "examples", "object_ids", "instruction", "previous_answer",
        "failure_reason"}},
      {"previous_answer.txt", {"answer"}},
      {"failure_reason.txt", {"reason"}},
  }};
  return *specs;
}

constexpr std::array<const char*, 3> kStyleFiles = {"style_full.txt", "style_no_explanation.txt",
                                                    "style_no_comment.txt"};

std::uint64_t Fnv1a(std::uint64_t h, absl::string_view s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// Text placed inside the codegen docstring must not close it.
std::string Indent(absl::string_view text, absl::string_view prefix) {
  std::string out;
  for (absl::string_view line : absl::StrSplit(absl::StripTrailingAsciiWhitespace(text), '\n')) {
    absl::StrAppend(&out, line.empty() ? "" : prefix, line, "\n");
  }
  return absl::StrReplaceAll(out, {{"\"\"\"", "'''"}});
}

absl::StatusOr<std::vector<PromptExample>> ParseExamples(absl::string_view file,
                                                         absl::string_view text) {
  std::vector<std::string> chunks;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    if (absl::StartsWith(line, "def ")) chunks.emplace_back();
    if (chunks.empty()) {
      if (!absl::StripAsciiWhitespace(line).empty() &&
          !absl::StartsWith(absl::StripLeadingAsciiWhitespace(line), "#")) {
        return absl::InvalidArgumentError(
            absl::StrCat(file, ": text before the first example: '", line, "'"));
      }
      continue;
    }
    absl::StrAppend(&chunks.back(), line, "\n");
  }
  std::vector<PromptExample> examples;
  for (auto& chunk : chunks) {
    PromptExample ex;
    ex.code = std::string(absl::StripTrailingAsciiWhitespace(chunk));
    const std::size_t open = ex.code.find("\"\"\"");
    const std::size_t close = open == std::string::npos ? open : ex.code.find("\"\"\"", open + 3);
    const absl::string_view header = absl::string_view(ex.code).substr(0, ex.code.find('\n'));
    if (close == std::string::npos) {
      return absl::InvalidArgumentError(
          absl::StrCat(file, ": example '", header, "' has no docstring instruction"));
    }
    std::vector<absl::string_view> words =
        absl::StrSplit(absl::string_view(ex.code).substr(open + 3, close - open - 3),
                       absl::ByAnyChar(" \n\t"), absl::SkipEmpty());
    ex.instruction = absl::StrJoin(words, " ");
    // Run every variant: all must work and agree, or the ablations would teach wrong code.
    const std::string as_question = absl::StrCat("def question():", ex.code.substr(header.size()));
    for (PromptVariant v :
         {PromptVariant::kFull, PromptVariant::kNoExplanation, PromptVariant::kNoComment}) {
      auto out = codegen::RunGeneratedCode(ApplyVariant(as_question, v));
      if (!out.ok()) {
        return absl::InvalidArgumentError(absl::StrCat(file, ": example '", header, "' (variant ",
                                                       AbslView(VariantName(v)),
                                                       ") does not run: ", out.status().message()));
      }
      if (v == PromptVariant::kFull) {
        ex.formula = out->formula;
      } else if (out->formula != ex.formula) {
        return absl::InvalidArgumentError(absl::StrCat(file, ": example '", header, "' variant ",
                                                       AbslView(VariantName(v)),
                                                       " gives a different formula"));
      }
    }
    examples.push_back(std::move(ex));
  }
  if (examples.empty()) return absl::InvalidArgumentError(absl::StrCat(file, ": no examples"));
  return examples;
}

const std::string* FindFile(const std::map<std::string, std::string>& files,
                            const std::string& path) {
  auto it = files.find(path);
  return it == files.end() ? nullptr : &it->second;
}

absl::StatusOr<std::string> RequireFile(const std::map<std::string, std::string>& files,
                                        const std::string& path) {
  const std::string* f = FindFile(files, path);
  if (f == nullptr) return absl::NotFoundError(absl::StrCat("prompt file ", path, " is missing"));
  return *f;
}

}  // namespace

std::string FormatObjectIds(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    absl::StrAppend(&out, "'object_", i + 1, "' : '", names[i], "'\n");
  }
  return out;
}

absl::StatusOr<std::shared_ptr<const PromptLibrary>> PromptLibrary::FromFiles(
    const std::map<std::string, std::string>& files, std::string origin) {
  std::shared_ptr<PromptLibrary> lib(new PromptLibrary());
  lib->origin_ = std::move(origin);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const auto& [path, content] : files) {
    h = Fnv1a(Fnv1a(h, path), absl::string_view("\0", 1));
    h = Fnv1a(Fnv1a(h, content), absl::string_view("\0", 1));
  }
  lib->version_ = absl::StrCat(absl::Hex(h, absl::kZeroPad16));

  for (const auto& spec : TemplateSpecs()) {
    auto text = RequireFile(files, spec.file);
    if (!text.ok()) return text.status();
    auto t = PromptTemplate::Parse(spec.file, *text, spec.placeholders);
    if (!t.ok()) return t.status();
    lib->templates_.push_back(*std::move(t));
  }
  for (std::size_t i = 0; i < kStyleFiles.size(); ++i) {
    auto text = RequireFile(files, kStyleFiles[i]);
    if (!text.ok()) return text.status();
    lib->styles_[i] = *text;
  }

  std::set<std::string> domain_names;
  for (const auto& [path, content] : files) {
    std::vector<std::string> parts = absl::StrSplit(path, '/');
    if (parts.size() == 3 && parts[0] == "examples") domain_names.insert(parts[1]);
  }
  for (const auto& name : domain_names) {
    PromptDomain d;
    d.name = name;
    const std::string base = absl::StrCat("examples/", name, "/");
    auto objects = RequireFile(files, base + "object_identification.txt");
    auto code = RequireFile(files, base + "codegen.py");
    auto notes = RequireFile(files, base + "notes.txt");
    for (const auto* s : {&objects, &code, &notes}) {
      if (!s->ok()) return s->status();
    }
    d.object_examples = *objects;
    d.notes = *notes;
    auto examples = ParseExamples(base + "codegen.py", *code);
    if (!examples.ok()) return examples.status();
    d.examples = *std::move(examples);
    if (const std::string* list = FindFile(files, base + "objects.txt")) {
      for (absl::string_view line : absl::StrSplit(*list, '\n', absl::SkipWhitespace())) {
        d.objects.emplace_back(absl::StripAsciiWhitespace(line));
      }
    }
    for (std::size_t v = 0; v < 3; ++v) {
      std::vector<std::string> codes;
      for (const auto& ex : d.examples) {
        codes.push_back(ApplyVariant(ex.code, static_cast<PromptVariant>(v)));
      }
      d.codegen_examples[v] = absl::StrJoin(codes, "\n\n\n");
    }
    for (const auto& ex : d.examples) {
      absl::StrAppend(&d.direct_examples, "Instruction: ", ex.instruction,
                      "\nLTL: ", ltl::ToSpot(ex.formula), "\n\n");
    }
    lib->domains_.emplace(name, std::move(d));
  }
  if (!lib->domains_.count(kDefaultDomain)) {
    return absl::NotFoundError(absl::StrCat("prompt set has no examples/", AbslView(kDefaultDomain),
                                            "/ (the default domain)"));
  }
  return std::shared_ptr<const PromptLibrary>(std::move(lib));
}

absl::StatusOr<std::shared_ptr<const PromptLibrary>> PromptLibrary::LoadDir(
    const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return absl::NotFoundError(absl::StrCat("prompt directory ", dir, " does not exist"));
  }
  std::map<std::string, std::string> files;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string ext = it->path().extension().string();
    if (ext != ".txt" && ext != ".py") continue;
    std::ifstream in(it->path(), std::ios::binary);
    std::stringstream buf;
    buf << in.rdbuf();
    if (!in.good() && !in.eof()) {
      return absl::InternalError(absl::StrCat("cannot read ", it->path().string()));
    }
    files[fs::relative(it->path(), dir).generic_string()] = buf.str();
  }
  if (ec) return absl::InternalError(absl::StrCat("cannot list ", dir, ": ", ec.message()));
  return FromFiles(files, dir);
}

std::vector<std::string> PromptLibrary::DomainNames() const {
  std::vector<std::string> out;
  for (const auto& [name, d] : domains_) out.push_back(name);
  return out;
}

absl::StatusOr<const PromptDomain*> PromptLibrary::Domain(std::string_view name_in) const {
  const absl::string_view name = AbslView(name_in);
  auto it = domains_.find(name_in);
  if (it == domains_.end()) {
    return absl::NotFoundError(absl::StrCat("no prompt examples for domain '", name,
                                            "' (have: ", absl::StrJoin(DomainNames(), ", "), ")"));
  }
  return &it->second;
}

std::map<std::string, std::string, std::less<>> PromptLibrary::RetryValues(const RetryNote& retry,
                                                                           bool indent) const {
  std::map<std::string, std::string, std::less<>> values;
  if (!retry.previous_answer.empty()) {
    values["previous_answer"] = templates_[kPreviousAnswer].Render(
        {{"answer", indent ? Indent(retry.previous_answer, "    ") : retry.previous_answer}});
  }
  if (!retry.failure_reason.empty()) {
    values["failure_reason"] = templates_[kFailureReason].Render(
        {{"reason", indent ? absl::StrReplaceAll(retry.failure_reason, {{"\n", "\n    "}})
                           : retry.failure_reason}});
  }
  return values;
}

std::string PromptLibrary::ObjectIdentification(const PromptDomain& domain,
                                                std::string_view object_ids,
                                                std::string_view instruction,
                                                const RetryNote& retry) const {
  auto values = RetryValues(retry, false);
  values["examples"] = domain.object_examples;
  values["object_ids"] = std::string(object_ids);
  values["instruction"] = std::string(instruction);
  return templates_[kObjectIdentification].Render(values);
}

std::string PromptLibrary::Codegen(const PromptDomain& domain, PromptVariant variant,
                                   std::string_view instruction, const RetryNote& retry) const {
  auto values = RetryValues(retry, true);
  const auto v = static_cast<std::size_t>(variant);
  values["style"] = styles_[v];
  values["domain_notes"] = Indent(domain.notes, "# ");
  values["examples"] = domain.codegen_examples[v];
  values["instruction"] = std::string(instruction);
  return templates_[kCodegen].Render(values);
}

std::string PromptLibrary::Direct(const PromptDomain& domain, std::string_view object_ids,
                                  std::string_view instruction, const RetryNote& retry) const {
  auto values = RetryValues(retry, false);
  values["domain_notes"] = domain.notes;
  values["examples"] = domain.direct_examples;
  values["object_ids"] = std::string(object_ids);
  values["instruction"] = std::string(instruction);
  return templates_[kDirect].Render(values);
}

absl::StatusOr<std::string> FindPromptDir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("LTLCG_PROMPT_DIR"); env != nullptr && *env) {
    candidates.emplace_back(env);
  } else {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const fs::path bin = exe.parent_path();
      candidates.push_back(bin / ".." / "prompts");
      candidates.push_back(bin / ".." / ".." / "prompts");
      candidates.push_back(bin / ".." / "share" / "ltlcodegen" / "prompts");
    }
    if (*LTLCG_SOURCE_PROMPT_DIR) candidates.emplace_back(LTLCG_SOURCE_PROMPT_DIR);
  }
  std::vector<std::string> tried;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::exists(c / "codegen.txt", ec)) return fs::weakly_canonical(c, ec).string();
    tried.push_back(c.string());
  }
  return absl::NotFoundError(absl::StrCat("no prompt directory found (tried ",
                                          absl::StrJoin(tried, ", "),
                                          "); pass --prompt-dir or set LTLCG_PROMPT_DIR"));
}

}  // namespace ltlcg::translate
