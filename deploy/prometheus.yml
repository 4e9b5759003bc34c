# Prometheus scraping the planning service (deploy/docker-compose.yml).
global:
  scrape_interval: 5s
scrape_configs:
  - job_name: ltlcg
    static_configs:
      - targets: ["ltlcg-server:9464"]
