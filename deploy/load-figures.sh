#!/usr/bin/env bash
# The load figures of issue 6 section 1 (BENCHMARKS.md, "Load"), reproducibly, on loopback:
#
#   1. zero errors at 64 concurrent clients for LTLCG_LOAD_SECONDS (default 60) with the mix
#      plan:70,translate:20,upload:10, the mock LLM adding 1 s to every translation;
#   2. Plan p99 alone (before and after) vs while 100 translations wait on the LLM (two
#      loadtest processes):
#      a. replies after 1 s (translations complete and restart, about 95 a second),
#      b. replies after 30 s (all 100 only wait during the Plan run);
#   3. server RSS (from /proc) under a session flood, for two --max_sessions values.
#
# The LLM is ltlcg-mock-llm with tests/data/loadtest_mock_fixtures.jsonl: a TEST tool that
# replays canned replies (here each code-generation reply after 1 s), not a language model.
#
#   deploy/load-figures.sh [BUILD_DIR]      (default: build; needs ltlcg, ltlcg-server,
#                                            ltlcg-mock-llm in BUILD_DIR/bin)
#   LTLCG_LOAD_OUT=out/load  LTLCG_LOAD_SECONDS=60  LTLCG_LOAD_STEPS="1 2 3"
#
# Every process it starts is stopped on exit. JSON results land in $LTLCG_LOAD_OUT.
set -euo pipefail

cd "$(dirname "$0")/.."
BUILD=${1:-build}
BIN=$BUILD/bin
OUT=${LTLCG_LOAD_OUT:-out/load}
SECONDS_MIX=${LTLCG_LOAD_SECONDS:-60}
STEPS=${LTLCG_LOAD_STEPS:-"1 2 3"}
FIXTURES=tests/data/loadtest_mock_fixtures.jsonl
mkdir -p "$OUT"
for b in ltlcg ltlcg-server ltlcg-mock-llm; do
  [[ -x $BIN/$b ]] || { echo "load-figures: $BIN/$b missing; build it first" >&2; exit 2; }
done

PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

# wait_listening FILE: the port of the first "listening on HOST:PORT" line (10 s at most).
wait_listening() {
  local file=$1 pattern=${2:-^listening on}
  for _ in $(seq 1 100); do
    if grep -q "$pattern" "$file" 2>/dev/null; then
      grep -m1 "$pattern" "$file" | sed -E 's/.*:([0-9]+).*/\1/'
      return 0
    fi
    sleep 0.1
  done
  echo "load-figures: no '$pattern' in $file" >&2
  return 1
}

# start_mock NAME FIXTURES: an ltlcg-mock-llm replaying FIXTURES; sets MOCK_PORT, which the
# servers started after it talk to.
start_mock() {
  "$BIN/ltlcg-mock-llm" --port 0 --fixtures "$2" >"$OUT/$1.out" 2>"$OUT/$1.err" &
  PIDS+=($!)
  MOCK_PORT=$(wait_listening "$OUT/$1.out")
}

# start_server NAME [FLAGS...]: sets SERVER_PID, PORT, METRICS_PORT.
start_server() {
  local name=$1
  shift
  "$BIN/ltlcg-server" --listen 127.0.0.1:0 --metrics_listen 127.0.0.1:0 \
    --llm_url "http://127.0.0.1:$MOCK_PORT/v1" --llm_model mock "$@" \
    >"$OUT/$name.server.out" 2>"$OUT/$name.server.log" &
  SERVER_PID=$!
  PIDS+=("$SERVER_PID")
  PORT=$(wait_listening "$OUT/$name.server.out")
  METRICS_PORT=$(wait_listening "$OUT/$name.server.out" "^metrics listening on")
}

stop_server() {
  kill -TERM "$SERVER_PID"
  wait "$SERVER_PID" || true
}

rss_kb() { awk '/^VmRSS/ {print $2}' "/proc/$1/status"; }

loadtest() { "$BIN/ltlcg" loadtest --target "127.0.0.1:$PORT" --json "$@"; }

summary() {  # summary FILE RPC: calls, errors, ok/s, p50/p95/p99
  python3 - "$1" "$2" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
rpc = r["rpcs"].get(sys.argv[2], {})
lat = rpc.get("latency_ms", {})
print(f'{sys.argv[2]}: {rpc.get("calls", 0)} calls, {rpc.get("errors", 0)} errors, '
      f'{rpc.get("throughput_rps", 0):.1f}/s, p50 {lat.get("p50", 0):.2f} ms, '
      f'p95 {lat.get("p95", 0):.2f} ms, p99 {lat.get("p99", 0):.2f} ms')
EOF
}

start_mock mock "$FIXTURES"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)," \
  "load average $(cut -d' ' -f1-3 /proc/loadavg)"

if [[ " $STEPS " == *" 1 "* ]]; then
  echo "== 1. 64 clients, ${SECONDS_MIX} s, plan:70,translate:20,upload:10, mock LLM +1 s"
  start_server mix
  set +e
  loadtest --clients 64 --duration "$SECONDS_MIX" --mix plan:70,translate:20,upload:10 \
    >"$OUT/mix64.json"
  echo "exit $? ($OUT/mix64.json)"
  set -e
  python3 - "$OUT/mix64.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
print('requests', r['requests'], 'errors', r['errors'], 'ok/s %.1f' % r['throughput_rps'])
for e in r['error_details']:
    print(' ', e)
# Which connections the errors came from, and whether they lost their connection.
for i, c in enumerate(r['per_connection']):
    if c['errors'] or c['lost'] or c['connect_failures']:
        print(f"  connection {i}: {c['errors']} errors "
              f"({c.get('first_error_s', 0):.1f} s to {c.get('last_error_s', 0):.1f} s), "
              f"lost {c['lost']}x at {c['lost_at_s']}, {c['connect_failures']} failed connects")
EOF
  for rpc in Plan Translate UploadMap; do summary "$OUT/mix64.json" $rpc; done
  stop_server
fi

# plan_p99_while_translating NAME TRANSLATE_FLAGS...: Plan (4 clients, 20 s) alone, then while
# 100 translation clients keep translations in flight (started 6 s earlier), then alone again
# once they are done, on one server.
plan_p99_while_translating() {
  local name=$1
  shift
  start_server "$name" --llm_attempt_timeout 90s --llm_total_timeout 120s
  loadtest --clients 4 --duration 20 --mix plan:1 >"$OUT/${name}_plan_alone.json"
  loadtest --clients 100 --connections 8 --mix translate:1 "$@" >"$OUT/${name}_translate100.json" &
  TRANSLATE_PID=$!
  PIDS+=("$TRANSLATE_PID")
  sleep 6
  inflight=$(curl -s "http://127.0.0.1:$METRICS_PORT/metrics" |
    awk '/^ltlcg_inflight_translations/ {print $2}')
  loadtest --clients 4 --duration 20 --mix plan:1 >"$OUT/${name}_plan_with_translations.json"
  inflight_end=$(curl -s "http://127.0.0.1:$METRICS_PORT/metrics" |
    awk '/^ltlcg_inflight_translations/ {print $2}')
  wait "$TRANSLATE_PID" || true
  echo "translations in flight at the start / end of the plan run: ${inflight:-?} / ${inflight_end:-?}"
  # Plan alone once more, after the translations: the machine drifts (other tenants), so the
  # run with translations is compared with the mean of the runs before and after it.
  loadtest --clients 4 --duration 20 --mix plan:1 >"$OUT/${name}_plan_after.json"
  summary "$OUT/${name}_plan_alone.json" Plan
  summary "$OUT/${name}_plan_with_translations.json" Plan
  summary "$OUT/${name}_plan_after.json" Plan
  summary "$OUT/${name}_translate100.json" Translate
  python3 - "$OUT/${name}_plan_alone.json" "$OUT/${name}_plan_with_translations.json" \
    "$OUT/${name}_plan_after.json" <<'EOF2'
import json, sys
before, during, after = (json.load(open(f))["rpcs"]["Plan"]["latency_ms"] for f in sys.argv[1:4])
alone = {k: (before[k] + after[k]) / 2 for k in ("p50", "p99")}
print(f'Plan p99 with / without: {during["p99"] / alone["p99"]:.3f} (against before only '
      f'{during["p99"] / before["p99"]:.3f}, after only {during["p99"] / after["p99"]:.3f}); '
      f'p50: {during["p50"] / alone["p50"]:.3f} (target: p99 within 1.20)')
EOF2
  stop_server
}

if [[ " $STEPS " == *" 2 "* ]]; then
  # a. Every reply after 1 s: the 100 clients finish and restart about 95 translations a
  #    second, so this also measures what that translation work (prompts, sandbox, HTTP, in
  #    three processes) takes from Plan on the shared cores.
  echo "== 2a. Plan p99 alone vs with 100 translations in flight, replies after 1 s (churn)"
  plan_p99_while_translating p99 --duration 32
  # b. Every reply after 30 s: the 100 translations are all waiting through the whole Plan
  #    run and none completes, which isolates waiting itself (threads, queues, locks).
  echo "== 2b. Plan p99 alone vs with 100 translations waiting, replies after 30 s (no churn)"
  sed 's/"delay_ms": 1000/"delay_ms": 30000/' "$FIXTURES" >"$OUT/slow_fixtures.jsonl"
  fast_mock_port=$MOCK_PORT
  start_mock slow "$OUT/slow_fixtures.jsonl"
  plan_p99_while_translating p99_slow --duration 8 --timeout 60
  MOCK_PORT=$fast_mock_port  # step 3 talks to the 1 s mock again
fi

if [[ " $STEPS " == *" 3 "* ]]; then
  for max in 200 400; do
    echo "== 3. session flood (CreateSession + UploadMap), --max_sessions $max"
    start_server "flood$max" --max_sessions "$max"
    base=$(rss_kb "$SERVER_PID")
    peak=$base
    loadtest --clients 8 --duration 15 --mix session:1 >"$OUT/flood$max.json" &
    FLOOD_PID=$!
    PIDS+=("$FLOOD_PID")
    while kill -0 "$FLOOD_PID" 2>/dev/null; do
      now=$(rss_kb "$SERVER_PID")
      ((now > peak)) && peak=$now
      sleep 0.2
    done
    wait "$FLOOD_PID" || true
    python3 - "$OUT/flood$max.json" "$base" "$peak" "$max" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
ok = r["rpcs"]["CreateSession+UploadMap"]["ok"]
errs = ", ".join(f'{e["code"]} x{e["count"]}' for e in r["error_details"])
base, peak, cap = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
print(f'{r["requests"]} attempts, {ok} sessions created (cap {cap}), refused: {errs or "none"}; '
      f'RSS {base / 1024:.1f} MiB -> peak {peak / 1024:.1f} MiB '
      f'(+{(peak - base) / 1024:.1f} MiB, {(peak - base) / max(ok, 1):.1f} KiB per session)')
EOF
    stop_server
  done
fi
