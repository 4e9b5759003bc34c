#!/usr/bin/env bash
# The main job on embedded defaults: set up, build, then run the whole service loop on one
# machine and leave the results in out/demo/:
#   ltlcg-server (on-disk sessions in out/demo/sessions) <- upload deploy/demo/apartment.json
#   -> translate an instruction -> plan -> ltlcg-robot --sim follows the plan to completion
#   -> the plan rendered to out/demo/plan.svg.
# With no LTLCG_LLM_URL the LLM is ltlcg-mock-llm answering from deploy/demo/mock-llm-fixtures.jsonl:
# a MOCK with canned replies for the offline demo, not a language model. Set LTLCG_LLM_URL (and
# LTLCG_LLM_MODEL, OPENAI_API_KEY) to use a real OpenAI-compatible endpoint instead.
set -euo pipefail
cd "$(dirname "$0")/.."
instruction=${LTLCG_DEMO_INSTRUCTION:-"Go to the kitchen, then sit on the sofa, and never touch the chairs."}
out=out/demo
bin=build/bin

deploy/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${LTLCG_JOBS:-$(nproc)}" --target ltlcg ltlcg-server ltlcg-mock-llm ltlcg-robot

rm -rf "$out" && mkdir -p "$out/sessions"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

# Reads "listening on HOST:PORT" from a freshly started process' stdout log.
wait_listening() {
  local log=$1
  for _ in $(seq 1 100); do
    if grep -q 'listening on' "$log" 2>/dev/null; then
      grep -m1 -o 'listening on [^ ]*' "$log" | awk '{print $3}'
      return 0
    fi
    sleep 0.1
  done
  echo "demo: $log never said 'listening on'" >&2
  cat "$log" >&2
  return 1
}

llm_url=${LTLCG_LLM_URL:-}
llm_model=${LTLCG_LLM_MODEL:-mock}
if [[ -z "$llm_url" ]]; then
  echo "== LLM: ltlcg-mock-llm (MOCK, canned demo replies; set LTLCG_LLM_URL for a real model)"
  "$bin/ltlcg-mock-llm" --port 0 --fixtures deploy/demo/mock-llm-fixtures.jsonl \
    --log "$out/mock-llm-requests.jsonl" >"$out/mock-llm.log" 2>&1 &
  pids+=($!)
  llm_url="http://$(wait_listening "$out/mock-llm.log")/v1"
fi

echo "== ltlcg-server (sessions in $out/sessions, LLM $llm_url)"
"$bin/ltlcg-server" --listen=127.0.0.1:0 --metrics_listen=127.0.0.1:0 \
  --session_dir="$out/sessions" --prompt_dir=prompts --llm_url="$llm_url" --llm_model="$llm_model" \
  >"$out/server.log" 2>&1 &
pids+=($!)
target=$(wait_listening "$out/server.log")

ltlcg() { "$bin/ltlcg" "$@"; }
ltlcg health --target "$target"
session=$(ltlcg session create --target "$target" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["session_id"])')
echo "== session $session: upload deploy/demo/apartment.json"
ltlcg map upload --target "$target" --session "$session" deploy/demo/apartment.json
echo "== translate: $instruction"
ltlcg rpc translate --target "$target" --session "$session" --instruction "$instruction" --json \
  | tee "$out/translation.json"
formula=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["formula"])' "$out/translation.json")
echo "== plan: $formula"
ltlcg rpc plan --target "$target" --session "$session" --formula "$formula" --start 2.0,2.0 --json \
  >"$out/plan.json"
python3 -c 'import json,sys; p=json.load(open(sys.argv[1])); print("status", p.get("status"), "cost", p.get("cost"), "waypoints", len(p.get("waypoints", [])))' "$out/plan.json"
echo "== ltlcg-robot --sim follows the plan"
"$bin/ltlcg-robot" --target "$target" --session "$session" --formula "$formula" --start 2.0,2.0 --sim
ltlcg render --map deploy/demo/apartment.json --plan "$out/plan.json" --formula "$formula" -o "$out/plan.svg"
echo "== done: $out/plan.svg, $out/plan.json, $out/translation.json, $out/server.log"
