# core/llm: pluggable chat-completion backends behind one interface (backend.h): the
# OpenAI-compatible HTTP backend over libcurl and the scripted backend for unit tests.
ltlcg_library(ltlcg_llm
  SOURCES backend.cc chat_json.cc observer.cc openai_backend.cc retry_policy.cc
          scripted_backend.cc
  DEPS absl::status absl::statusor absl::strings CURL::libcurl nlohmann_json::nlohmann_json
       Threads::Threads)
