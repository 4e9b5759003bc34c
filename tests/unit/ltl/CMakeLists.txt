ltlcg_test(ltl_tests
  SOURCES parser_test.cc printer_test.cc lasso_eval_test.cc simplify_test.cc dataset_test.cc
          property_test.cc
  DEPS ltlcg_ltl nlohmann_json::nlohmann_json
  LABELS unit ltl
  TIMEOUT 120)
