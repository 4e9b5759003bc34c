# core/codegen: runs LLM-written Python in a sandbox of our own (never a real interpreter).
# reply text -> extract.h (code) -> lexer.h (tokens) -> parser.h (AST) -> interpreter.h
# (tree-walking evaluation with budgets) -> builtins.h (ap, ltl_* build core/ltl formulas).
ltlcg_library(ltlcg_codegen
  SOURCES builtins.cc errors.cc extract.cc interpreter.cc lexer.cc parser.cc sandbox.cc
          value.cc
  DEPS ltlcg_ltl absl::flat_hash_map absl::status absl::statusor absl::strings)
