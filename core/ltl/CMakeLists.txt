# core/ltl: formulas (AST, parsers, printers, simplification, evaluation on lasso words).
ltlcg_library(ltlcg_ltl
  SOURCES formula.cc parser.cc parse_spot.cc parse_lbt.cc printer.cc dialects.cc simplify.cc
          lasso_eval.cc random_formula.cc internal/lexing.cc internal/dag.cc
  DEPS absl::flat_hash_map absl::flat_hash_set absl::inlined_vector absl::status absl::statusor absl::strings
       absl::str_format)
