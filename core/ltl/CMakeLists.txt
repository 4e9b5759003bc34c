# core/ltl: formulas (AST, parsers, printers, simplification, evaluation on lasso words).
ltlcg_library(ltlcg_ltl
  SOURCES formula.cc
  DEPS absl::flat_hash_map absl::flat_hash_set absl::status absl::statusor absl::strings)
