#include "core/codegen/extract.h"

#include <algorithm>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/str_join.h"

namespace ltlcg::codegen {
namespace {

bool Consume(std::string_view* s, std::string_view prefix) {
  if (!s->starts_with(prefix)) return false;
  s->remove_prefix(prefix.size());
  return true;
}

std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (true) {
    std::size_t nl = text.find('\n');
    lines.push_back(text.substr(0, nl));
    if (nl == std::string_view::npos) return lines;
    text.remove_prefix(nl + 1);
  }
}

std::string LowerTrimmed(std::string_view s) {
  while (!s.empty() && absl::ascii_isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && absl::ascii_isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  std::string out(s);
  for (char& c : out) c = absl::ascii_tolower(static_cast<unsigned char>(c));
  return out;
}

bool IsIdentStart(char c) { return absl::ascii_isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsIdentChar(char c) { return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string_view LStrip(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

bool IsBlank(std::string_view s) { return LStrip(s).empty(); }

// Skips an identifier at the start of s; returns its length (0 if none).
std::size_t IdentLength(std::string_view s) {
  if (s.empty() || !IsIdentStart(s[0])) return 0;
  std::size_t i = 1;
  while (i < s.size() && IsIdentChar(s[i])) ++i;
  return i;
}

// `def name(` after optional indentation.
bool IsDefLine(std::string_view line) {
  std::string_view s = LStrip(line);
  if (!Consume(&s, "def") || s.empty() || (s[0] != ' ' && s[0] != '\t')) return false;
  s = LStrip(s);
  std::size_t n = IdentLength(s);
  if (n == 0) return false;
  s = LStrip(s.substr(n));
  return !s.empty() && s[0] == '(';
}

bool IsQuestionDef(std::string_view line) {
  std::string_view s = LStrip(line);
  if (!Consume(&s, "def") || s.empty() || (s[0] != ' ' && s[0] != '\t')) return false;
  s = LStrip(s);
  if (!Consume(&s, "question")) return false;
  return LStrip(s).starts_with("(");
}

// `import x` or `from x import y` (after optional indentation).
bool IsImportLine(std::string_view line) {
  std::string_view s = LStrip(line);
  if (Consume(&s, "import") && (s.starts_with(" ") || s.starts_with("\t"))) {
    s = LStrip(s);
    return IdentLength(s) > 0;
  }
  s = LStrip(line);
  if (!Consume(&s, "from") || !(s.starts_with(" ") || s.starts_with("\t"))) {
    return false;
  }
  s = LStrip(s);
  std::size_t i = 0;
  while (i < s.size() && (IsIdentChar(s[i]) || s[i] == '.')) ++i;
  if (i == 0) return false;
  s = LStrip(s.substr(i));
  return Consume(&s, "import") &&
         (s.empty() || s[0] == ' ' || s[0] == '\t' || s[0] == '(' || s[0] == '*');
}

bool IsPrefixLine(std::string_view line) {
  std::string_view s = line;
  if (!Consume(&s, "prefix")) return false;
  s = LStrip(s);
  return Consume(&s, "=") && !s.starts_with("=");
}

bool LooksLikeAssignment(std::string_view line, bool or_call);

// A column-0 line that opens a run of unfenced code: a def, an import, or an assignment
// (module constants such as `OBJECTS = [...]` or the paper's `prefix = True`).
bool StartsCode(std::string_view line) {
  if (line.empty() || line[0] == ' ' || line[0] == '\t') return false;
  return IsDefLine(line) || IsImportLine(line) || IsPrefixLine(line) ||
         LooksLikeAssignment(line, /*or_call=*/false);
}

// A column-0 line that reads as Python rather than prose: keeps a code run going.
bool LooksLikeTopLevelPython(std::string_view line) {
  if (StartsCode(line)) return true;
  for (std::string_view p :
       {"#", "@", ")", "]", "}", "else:", "elif ", "if ", "for ", "return", "print("}) {
    if (line.starts_with(p)) return true;
  }
  return LooksLikeAssignment(line, /*or_call=*/true);
}

// `name(...)` call statement, or assignment `a = ...`, `a, b = ...`, `a[i] = ...`, `a += ...`.
bool LooksLikeAssignment(std::string_view line, bool or_call) {
  std::size_t i = 0;
  while (true) {
    std::size_t n = IdentLength(line.substr(i));
    if (n == 0) return false;
    i += n;
    while (i < line.size() && line[i] == '.' && IdentLength(line.substr(i + 1)) > 0) {
      i += 1 + IdentLength(line.substr(i + 1));
    }
    if (i < line.size() && line[i] == '(') return or_call;
    std::string_view rest = LStrip(line.substr(i));
    if (rest.starts_with("[")) {
      std::size_t close = rest.find(']');
      if (close == std::string_view::npos) return false;
      rest = LStrip(rest.substr(close + 1));
    }
    if (rest.starts_with(",")) {
      rest = LStrip(rest.substr(1));
      i = line.size() - rest.size();
      continue;
    }
    if (!rest.empty() && std::string_view("+-*/%|&^").find(rest[0]) != std::string_view::npos) {
      rest = rest.substr(1);
    }
    return rest.starts_with("=") && !rest.starts_with("==");
  }
}

// Tracks brackets and triple-quoted strings across lines, so that a continuation line at
// column 0 (inside a call or a docstring) stays part of the code.
class Continuation {
 public:
  bool open() const { return depth_ > 0 || triple_ != 0; }
  void Feed(std::string_view line) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      char c = line[i];
      if (triple_) {
        if (c == '\\') {
          ++i;
        } else if (line.substr(i).starts_with(std::string(3, triple_))) {
          triple_ = 0;
          i += 2;
        }
        continue;
      }
      if (c == '#') return;
      if (c == '"' || c == '\'') {
        if (line.substr(i).starts_with(std::string(3, c))) {
          triple_ = c;
          i += 2;
          continue;
        }
        for (++i; i < line.size() && line[i] != c; ++i) {
          if (line[i] == '\\') ++i;
        }
        continue;
      }
      if (c == '(' || c == '[' || c == '{') ++depth_;
      if ((c == ')' || c == ']' || c == '}') && depth_ > 0) --depth_;
    }
  }
  void Reset() { depth_ = 0, triple_ = 0; }

 private:
  int depth_ = 0;
  char triple_ = 0;
};

struct Fence {
  char ch = 0;
  std::size_t length = 0;
  std::size_t indent = 0;
  std::string info;
};

// A fence opening or closing line: optional indentation, then ``` or ~~~ (3 or more).
bool ParseFence(std::string_view line, Fence* out) {
  std::size_t indent = 0;
  while (indent < line.size() && line[indent] == ' ') ++indent;
  std::string_view s = line.substr(indent);
  if (s.size() < 3 || (s[0] != '`' && s[0] != '~')) return false;
  std::size_t n = 0;
  while (n < s.size() && s[n] == s[0]) ++n;
  if (n < 3) return false;
  out->ch = s[0];
  out->length = n;
  out->indent = indent;
  out->info = LowerTrimmed(s.substr(n));
  return true;
}

bool IsClosing(std::string_view line, const Fence& open) {
  Fence f;
  return ParseFence(line, &f) && f.ch == open.ch && f.length >= open.length && f.info.empty();
}

bool PythonInfo(const std::string& info) {
  return info.empty() || info.starts_with("python") || info == "py" || info.starts_with("py ") ||
         info == "python3";
}

std::string Dedent(const std::vector<std::string_view>& lines) {
  std::size_t common = std::string_view::npos;
  for (std::string_view l : lines) {
    if (IsBlank(l)) continue;
    std::size_t n = 0;
    while (n < l.size() && (l[n] == ' ' || l[n] == '\t')) ++n;
    common = std::min(common, n);
  }
  if (common == std::string_view::npos) common = 0;
  std::string out;
  for (std::string_view l : lines) {
    out.append(IsBlank(l) ? std::string_view() : l.substr(std::min(common, l.size())));
    out += '\n';
  }
  return out;
}

void TrimTrailingBlankLines(std::vector<std::string_view>& lines) {
  while (!lines.empty() && IsBlank(lines.back())) lines.pop_back();
}

std::string Normalize(std::string_view reply) {
  Consume(&reply, "\xEF\xBB\xBF");
  std::string text;
  text.reserve(reply.size());
  for (std::size_t i = 0; i < reply.size(); ++i) {
    if (reply[i] == '\r') {
      if (i + 1 < reply.size() && reply[i + 1] == '\n') continue;
      text += '\n';
      continue;
    }
    text += reply[i];
  }
  // Reasoning models put drafts in <think>...</think>; only the answer counts.
  for (std::size_t open; (open = text.find("<think>")) != std::string::npos;) {
    std::size_t close = text.find("</think>", open);
    text.erase(open, close == std::string::npos ? std::string::npos : close + 8 - open);
  }
  return text;
}

}  // namespace

absl::StatusOr<std::string> ExtractCode(std::string_view reply) {
  const std::string text = Normalize(reply);
  const std::vector<std::string_view> lines = SplitLines(text);

  // 1. Fenced blocks.
  std::vector<std::string> blocks;
  std::vector<bool> fence_line(lines.size(), false);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Fence open;
    if (!ParseFence(lines[i], &open)) continue;
    fence_line[i] = true;
    std::vector<std::string_view> body;
    std::size_t j = i + 1;
    for (; j < lines.size() && !IsClosing(lines[j], open); ++j) {
      std::string_view l = lines[j];
      std::size_t strip = 0;
      while (strip < open.indent && strip < l.size() && l[strip] == ' ') ++strip;
      body.push_back(l.substr(strip));
    }
    if (j < lines.size()) fence_line[j] = true;
    bool has_def = false, has_question = false, has_import = false;
    for (std::string_view l : body) {
      has_def = has_def || IsDefLine(l);
      has_question = has_question || IsQuestionDef(l);
      has_import = has_import || IsImportLine(l);
    }
    if (has_question || (PythonInfo(open.info) && (has_def || has_import))) {
      TrimTrailingBlankLines(body);
      while (!body.empty() && IsBlank(body.front())) body.erase(body.begin());
      blocks.push_back(Dedent(body));
    }
    i = j;
  }
  bool any_def = false;
  for (const std::string& b : blocks) {
    for (std::string_view l : SplitLines(b)) any_def = any_def || IsDefLine(l);
  }
  if (any_def) return absl::StrJoin(blocks, "\n");

  // 2. Unfenced code runs between prose.
  std::vector<std::string_view> code;
  std::vector<std::string_view> run;
  Continuation cont;
  bool in_code = false;
  auto end_run = [&] {
    TrimTrailingBlankLines(run);
    if (!run.empty()) {
      if (!code.empty()) code.push_back("");
      code.insert(code.end(), run.begin(), run.end());
    }
    run.clear();
    cont.Reset();
    in_code = false;
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (fence_line[i]) continue;
    std::string_view l = lines[i];
    if (in_code && !cont.open() && !IsBlank(l) && l[0] != ' ' && l[0] != '\t' &&
        !LooksLikeTopLevelPython(l)) {
      end_run();
    }
    if (!in_code) {
      if (!StartsCode(l)) continue;
      in_code = true;
    }
    run.push_back(l);
    cont.Feed(l);
  }
  end_run();
  bool has_def = false;
  for (std::string_view l : code) has_def = has_def || IsDefLine(l);
  if (!has_def) return absl::InvalidArgumentError("no function 'question' found in the reply");
  return Dedent(code);
}

}  // namespace ltlcg::codegen
