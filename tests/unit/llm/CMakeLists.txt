# core/llm and the mock LLM's fixture logic; no network (HTTP paths: tests/integration).
ltlcg_test(llm_test
  SOURCES chat_json_test.cc fixtures_test.cc openai_config_test.cc retry_policy_test.cc
          scripted_backend_test.cc
  DEPS ltlcg_llm ltlcg_mock_llm_fixtures
  LABELS unit llm TIMEOUT 60)
