#!/usr/bin/env bash
# Builds the real Dockerfile without a Docker engine and checks the image works:
#  1. a `debootstrap --variant=minbase bookworm` tree imported as docker.io/library/debian:bookworm
#     (only when that image is not there yet),
#  2. `podman build --isolation=chroot --pull=never`,
#  3. the built image mounted, its ltlcg-server started under chroot as the image's non-root
#     user, and its health answered (grpc.health.v1 via the image's own `ltlcg health`) and its
#     /metrics served,
#  4. deploy/docker-compose.yml validated (structure and the services the README relies on).
# Usage: deploy/check-image.sh [--skip-build]
set -euo pipefail
cd "$(dirname "$0")/.."
export DEBIAN_FRONTEND=noninteractive
image=localhost/ltlcodegen:latest
base=docker.io/library/debian:bookworm
work=${LTLCG_IMAGE_WORK:-/var/tmp/ltlcg-image}

need=()
command -v podman >/dev/null || need+=(podman)
command -v debootstrap >/dev/null || need+=(debootstrap)
python3 -c 'import yaml' 2>/dev/null || need+=(python3-yaml)
if [[ ${#need[@]} -gt 0 ]]; then apt-get update -qq && apt-get install -y -qq "${need[@]}"; fi

if [[ "${1:-}" != "--skip-build" ]]; then
  if ! podman image exists "$base"; then
    echo "== debootstrap minbase bookworm -> $base"
    rm -rf "$work/rootfs" && mkdir -p "$work"
    debootstrap --variant=minbase bookworm "$work/rootfs" >"$work/debootstrap.log"
    tar -C "$work/rootfs" -c . | podman import - "$base"
  fi
  echo "== podman build"
  podman build --isolation=chroot --pull=never -t "$image" .
fi

echo "== run the image's ltlcg-server under chroot"
root=$(podman image mount "$image")
cleanup() {
  [[ -n "${server_pid:-}" ]] && kill "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null
  umount "$root/proc" "$root/dev" 2>/dev/null || true
  podman image unmount "$image" >/dev/null 2>&1 || true
}
trap cleanup EXIT
mount --bind /dev "$root/dev"
mount -t proc proc "$root/proc"
port=$((40000 + RANDOM % 10000)); mport=$((port + 1))
uid=$(chroot "$root" id -u ltlcg)
chroot --userspec="$uid:$uid" "$root" /usr/local/bin/ltlcg-server \
  --listen="127.0.0.1:$port" --metrics_listen="127.0.0.1:$mport" \
  --session_dir=/var/lib/ltlcg/sessions --prompt_dir=/usr/share/ltlcg/prompts &
server_pid=$!
for _ in $(seq 1 50); do
  if chroot "$root" /usr/local/bin/ltlcg health --target "127.0.0.1:$port" >/dev/null 2>&1; then break; fi
  sleep 0.2
done
chroot "$root" /usr/local/bin/ltlcg health --target "127.0.0.1:$port"
curl -fsS "http://127.0.0.1:$mport/metrics" | grep -q '^ltlcg_' && echo "metrics: ok"
echo "runtime user: $(chroot "$root" id ltlcg)"

echo "== compose file"
# podman-compose 1.0.3 (bookworm) has no `config` subcommand; parse and check the file instead.
python3 - deploy/docker-compose.yml <<'PY'
import sys, yaml
c = yaml.safe_load(open(sys.argv[1]))
s = c["services"]
assert {"ltlcg-server", "prometheus", "mock-llm"} <= set(s), s.keys()
assert "offline" in s["mock-llm"].get("profiles", []), "mock-llm must be in the offline profile"
assert any(v.startswith("sessions:") for v in s["ltlcg-server"]["volumes"]), "sessions volume"
assert "OPENAI_API_KEY" in s["ltlcg-server"]["environment"], "OPENAI_API_KEY passes through"
print("compose: ok (%s)" % ", ".join(sorted(s)))
PY
echo "check-image: OK"
