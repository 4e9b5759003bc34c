# core/codegen: reply extraction, the Python-subset sandbox, its error messages and limits.
ltlcg_test(codegen_test
  SOURCES extract_test.cc sandbox_test.cc errors_test.cc limits_test.cc
  DEPS ltlcg_codegen ltlcg_ltl
  TIMEOUT 60)
