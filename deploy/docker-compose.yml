# LTLCodeGen planning service with Prometheus scraping it.
#   OPENAI_API_KEY=... docker compose -f deploy/docker-compose.yml up
# Offline (the MOCK LLM: canned demo replies for tests and demos, no model behind it):
#   LTLCG_LLM_URL=http://mock-llm:8080/v1 LTLCG_LLM_MODEL=mock \
#     docker compose -f deploy/docker-compose.yml --profile offline up
name: ltlcodegen

# The one image of this repo's Dockerfile. Every service that runs it can also build it, so
# `--profile offline up` never tries to pull localhost/ltlcodegen from a registry.
x-ltlcg-image: &ltlcg-image
  build:
    context: ..
    dockerfile: Dockerfile
  image: localhost/ltlcodegen:latest

services:
  ltlcg-server:
    <<: *ltlcg-image
    ports: ["50051:50051", "9464:9464"]
    volumes:
      - sessions:/var/lib/ltlcg/sessions
    environment:
      OPENAI_API_KEY: ${OPENAI_API_KEY:-}
      LTLCG_LLM_URL: ${LTLCG_LLM_URL:-https://api.openai.com/v1}
      LTLCG_LLM_MODEL: ${LTLCG_LLM_MODEL:-gpt-4o}
    restart: unless-stopped
    stop_grace_period: 15s

  prometheus:
    image: docker.io/prom/prometheus:v2.53.0
    volumes:
      - ./prometheus.yml:/etc/prometheus/prometheus.yml:ro
    ports: ["9090:9090"]
    depends_on: [ltlcg-server]

  mock-llm:
    <<: *ltlcg-image
    profiles: ["offline"]
    entrypoint: ["ltlcg-mock-llm"]
    command: ["--bind", "0.0.0.0", "--port", "8080",
              "--fixtures", "/usr/share/ltlcg/demo/mock-llm-fixtures.jsonl"]

volumes:
  sessions: {}
