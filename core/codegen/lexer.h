// Tokenizer for the sandbox's Python subset, with Python's INDENT/DEDENT rules.
//
// Computes the token stream of `source`: names, integers, string literals (single, double,
// triple-quoted, with r/f/u prefixes; escapes decoded except in f-strings, whose raw body the
// parser splits), operators, NEWLINE at the end of each logical line, INDENT/DEDENT when the
// indentation grows or shrinks (tabs advance to the next multiple of 8, as in CPython), and
// one END. Comments and blank lines produce nothing; lines join inside brackets and after a
// trailing backslash. O(|source|).
//
// Errors: SyntaxError / IndentationError with the line, e.g. an unterminated string, an
// unindent that matches no outer level, a float literal, a character Python would reject.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/codegen/limits.h"

namespace ltlcg::codegen {

enum class TokenKind : std::uint8_t {
  kName,
  kInt,
  kString,
  kOp,
  kNewline,
  kIndent,
  kDedent,
  kEnd,
};

struct Token {
  TokenKind kind;
  int line = 0;
  // kName: the name; kOp: the operator; kString: the decoded value, or for f-strings the raw
  // body between the quotes.
  std::string text;
  std::int64_t int_value = 0;
  bool keyword = false;  // kName that is a Python keyword (True, def, lambda, ...)
  bool fstring = false;
  bool raw = false;  // r-prefix: backslashes are literal (f-string parts need to know)
};

// `expression_only`: the source is one expression (an f-string replacement field): newlines
// are whitespace and no NEWLINE/INDENT/DEDENT tokens are produced. `first_line` numbers the
// first line of `source`.
absl::StatusOr<std::vector<Token>> Tokenize(std::string_view source, const SandboxLimits& limits,
                                            int first_line = 1, bool expression_only = false);

bool IsPythonKeyword(std::string_view name);

// Decodes the backslash escapes of a (non-raw) string literal body, as Python does; unknown
// escapes stay as written. `line` is for the error on a malformed \x or \u escape.
absl::StatusOr<std::string> DecodeEscapes(std::string_view body, int line);

}  // namespace ltlcg::codegen
