#!/usr/bin/env bash
# Builds the real Dockerfile without a Docker engine and checks that the image works and that
# deploy/docker-compose.yml fits it. A developer check (needs root and podman), not part of CI.
#
#  1. base: docker.io/library/debian:bookworm must be a `debootstrap --variant=minbase bookworm`
#     tree; if the image is missing it is imported from --base-tar FILE (a tar of such a tree)
#     or made with debootstrap.
#  2. `podman build --isolation=chroot --pull=never --format docker` (docker format: the OCI
#     format has no HEALTHCHECK and podman would silently drop it).
#  3. The image's configuration: non-root user, HEALTHCHECK, entrypoint, ports, volume.
#  4. `podman image mount`, then, inside private mount + network + PID namespaces (so nothing
#     outlives the check and the image's fixed ports 50051/9464 clash with nothing):
#     every shipped binary resolves its shared libraries; the compose file's `offline` mock LLM
#     starts exactly as compose would start it; the image's ENTRYPOINT + CMD start ltlcg-server
#     as the image's user, with a fresh directory as the sessions volume and the compose file's
#     environment; the image's own HEALTHCHECK command must report SERVING; /metrics must serve
#     ltlcg_ metrics; the image's `ltlcg` then creates a session, uploads the demo map,
#     translates (MOCK LLM) and plans; after SIGTERM and a restart the session is still there.
#  5. deploy/docker-compose.yml checked against the image and the repo (podman-compose 1.0.3 in
#     bookworm has no `config` subcommand, so the file is parsed): services, images, build
#     context, ports vs EXPOSE and the listen flags, the sessions volume vs VOLUME, the offline
#     profile, OPENAI_API_KEY passed through, every LTLCG_ variable a real server flag,
#     Prometheus' scrape target.
# Everything it mounts or starts is undone on exit; it can be run again at any time.
#
# Usage: deploy/check-image.sh [--skip-build] [--committed | --rev REV] [--base-tar FILE]
#   --skip-build  check the image already built
#   --committed   build from `git archive HEAD` instead of the working tree (a shared checkout
#                 may hold other people's unfinished edits); --rev REV: from that revision
# The build stage copies only the build's inputs, so a re-run after editing docs, deploy/ or
# tests reuses the compiled layer and takes a minute or two; a source change means a full
# build (20-40 minutes on two cores).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
image=${LTLCG_IMAGE:-localhost/ltlcodegen:latest}
base=docker.io/library/debian:bookworm

fail() { echo "check-image: FAIL: $*" >&2; exit 1; }
say() { echo "== $*"; }

# ---- 4. inside the namespaces (re-executed by the outer part below) ----------------------------
if [[ "${1:-}" == "--inside" ]]; then
  root=$2 state=$3
  uid=$(<"$state/uid") gid=$(<"$state/gid") workdir=$(<"$state/workdir")
  mapfile -t entry <"$state/entrypoint"
  mapfile -t health <"$state/healthcheck"
  mapfile -t mock <"$state/mock-llm"
  mapfile -t imgenv <"$state/env"
  mapfile -t composeenv <"$state/compose-env"
  mount --make-rprivate /
  ip link set lo up
  mount -t proc proc "$root/proc"
  mount --bind /dev "$root/dev"
  mount -t tmpfs tmpfs "$root/tmp"
  mount --bind "$state/sessions" "$root/var/lib/ltlcg/sessions"  # the compose volume
  # As the container runtime would: the image's user, environment and working directory.
  # (An array, not a function: started with &, $! is then the server itself, exec after exec.)
  as_image_user=(chroot --userspec="$uid:$gid" --groups="$gid" "$root" /usr/bin/env -i
    "${imgenv[@]}" "${composeenv[@]}" /bin/sh -c 'cd "$0" && exec "$@"' "$workdir")
  wait_for() {  # wait_for LOG PATTERN PID
    for _ in $(seq 1 150); do
      grep -q "$2" "$1" 2>/dev/null && return 0
      kill -0 "$3" 2>/dev/null || { cat "$1" >&2; fail "process exited before '$2'"; }
      sleep 0.2
    done
    cat "$1" >&2; fail "no '$2' within 30 s"
  }

  say "mock LLM as compose's offline profile starts it: ${mock[*]}"
  "${as_image_user[@]}" "${mock[@]}" >"$state/mock-llm.log" 2>&1 &
  mock_pid=$!
  wait_for "$state/mock-llm.log" "listening on" "$mock_pid"

  start_server() {
    "${as_image_user[@]}" "${entry[@]}" >"$state/server.log" 2>&1 &
    server_pid=$!
    wait_for "$state/server.log" "listening on" "$server_pid"
  }
  say "ltlcg-server as the image starts it (uid $uid): ${entry[*]}"
  say "  environment from compose: ${composeenv[*]}"
  start_server
  ok=0
  for _ in $(seq 1 30); do  # the HEALTHCHECK's retries, faster
    if "${as_image_user[@]}" "${health[@]}" >"$state/health.out" 2>&1; then ok=1; break; fi
    sleep 0.5
  done
  [[ $ok -eq 1 ]] || { cat "$state/health.out" "$state/server.log" >&2; fail "HEALTHCHECK ${health[*]}"; }
  echo "HEALTHCHECK ${health[*]}: $(cat "$state/health.out")"
  grep -q SERVING "$state/health.out" || fail "health did not say SERVING"
  ps -o user=,uid=,args= -p "$server_pid" | sed 's/^/server process: /'
  [[ "$(ps -o uid= -p "$server_pid" | tr -d ' ')" == "$uid" ]] || fail "server does not run as uid $uid"

  metrics=$(curl -fsS http://127.0.0.1:9464/metrics) || fail "/metrics on :9464"
  grep -q '^ltlcg_live_sessions' <<<"$metrics" || fail "/metrics has no ltlcg_live_sessions"
  echo "metrics: $(grep -c '^ltlcg_' <<<"$metrics") ltlcg_ samples on :9464"

  say "the image's ltlcg: session, demo map, translate (MOCK LLM), plan"
  t=(--target 127.0.0.1:50051)
  session=$("${as_image_user[@]}" ltlcg session create "${t[@]}" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["session_id"])')
  "${as_image_user[@]}" ltlcg map upload "${t[@]}" --session "$session" /usr/share/ltlcg/demo/apartment.json
  "${as_image_user[@]}" ltlcg rpc translate "${t[@]}" --session "$session" --json \
    --instruction "Go to the kitchen, then sit on the sofa, and never touch the chairs." >"$state/translate.json"
  formula=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["formula"])' "$state/translate.json")
  echo "translated: $formula"
  "${as_image_user[@]}" ltlcg rpc plan "${t[@]}" --session "$session" --formula "$formula" --start 2.0,2.0 --json >"$state/plan.json"
  python3 -c 'import json,sys; p=json.load(open(sys.argv[1])); assert p["cost"] > 0, p; print("planned: cost %.2f m, %d waypoints" % (p["cost"], len(p["waypoints"])))' "$state/plan.json"

  say "SIGTERM, restart: the session is on the volume"
  kill -TERM "$server_pid"
  rc=0; wait "$server_pid" || rc=$?
  [[ $rc -eq 0 ]] || { cat "$state/server.log" >&2; fail "ltlcg-server exited $rc on SIGTERM"; }
  ls -ln "$state/sessions" | sed 's/^/  volume: /'
  start_server
  "${as_image_user[@]}" ltlcg session get "${t[@]}" "$session" >/dev/null || fail "session $session lost across a restart"
  echo "session $session survived the restart"
  kill -TERM "$server_pid" "$mock_pid"; wait || true
  exit 0
fi

# ---- outer part ------------------------------------------------------------------------------
build=1 rev="" base_tar=${LTLCG_BASE_TAR:-}
while [[ $# -gt 0 ]]; do
  case $1 in
    --skip-build) build=0 ;;
    --committed) rev=HEAD ;;
    --rev) rev=$2; shift ;;
    --base-tar) base_tar=$2; shift ;;
    *) echo "usage: deploy/check-image.sh [--skip-build] [--committed | --rev REV] [--base-tar FILE]" >&2; exit 2 ;;
  esac
  shift
done

[[ $(id -u) -eq 0 ]] || { echo "check-image: run as root (podman image mount, chroot, namespaces)" >&2; exit 2; }
need=()
command -v podman >/dev/null || need+=(podman)
python3 -c 'import yaml' 2>/dev/null || need+=(python3-yaml)
command -v unshare >/dev/null || need+=(util-linux)
command -v ip >/dev/null || need+=(iproute2)
command -v curl >/dev/null || need+=(curl)
if ! podman image exists "$base" 2>/dev/null && [[ -z "$base_tar" ]]; then
  command -v debootstrap >/dev/null || need+=(debootstrap)
fi
if [[ ${#need[@]} -gt 0 ]]; then
  echo "check-image: missing tools; install them with: apt-get install ${need[*]}" >&2
  echo "  (podman-compose is optional: this script checks the compose file itself)" >&2
  exit 2
fi

work=$(mktemp -d /var/tmp/ltlcg-check-image.XXXXXX)
root=""
cleanup() {
  [[ -n "$root" ]] && podman image unmount "$image" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

if [[ $build -eq 1 ]]; then
  if ! podman image exists "$base"; then
    if [[ -n "$base_tar" ]]; then
      say "import $base_tar as $base"
      podman import "$base_tar" "$base" >/dev/null
    else
      say "debootstrap --variant=minbase bookworm -> $base"
      debootstrap --variant=minbase bookworm "$work/rootfs" >"$work/debootstrap.log"
      tar -C "$work/rootfs" -c . | podman import - "$base" >/dev/null
      rm -rf "$work/rootfs"
    fi
  fi
  context=.
  if [[ -n "$rev" ]]; then
    context="$work/context"; mkdir "$context"
    git archive "$rev" | tar -x -C "$context"
    say "podman build of $rev = $(git rev-parse --short "$rev") (committed files only)"
  else
    say "podman build of the working tree"
  fi
  started=$(date +%s)
  nice -n 10 podman build --isolation=chroot --pull=never --format docker --force-rm \
    -t "$image" "$context"
  echo "build time: $(( $(date +%s) - started )) s"
fi
podman image exists "$image" || fail "no image $image (run without --skip-build)"

say "image configuration"
podman image inspect "$image" >"$work/inspect.json"
python3 - "$work/inspect.json" "$work" <<'PY'
import json, sys
img = json.load(open(sys.argv[1]))[0]
cfg = img["Config"]
work = sys.argv[2]
def need(ok, what):
    if not ok:
        sys.exit("check-image: FAIL: image: " + what)
user = cfg.get("User", "")
need(user not in ("", "root", "0") and not user.startswith("0:"), "runs as root (User=%r)" % user)
hc = img.get("Healthcheck") or cfg.get("Healthcheck") or {}
test = hc.get("Test") or []
need(test[:1] == ["CMD"] and len(test) > 1, "no HEALTHCHECK (OCI format drops it: build with --format docker)")
entry = (cfg.get("Entrypoint") or []) + (cfg.get("Cmd") or [])
need(entry[:1] == ["ltlcg-server"], "ENTRYPOINT is not ltlcg-server: %r" % entry)
ports = sorted(cfg.get("ExposedPorts", {}))
need(ports == ["50051/tcp", "9464/tcp"], "EXPOSE %r" % ports)
vols = sorted(cfg.get("Volumes") or {})
need(vols == ["/var/lib/ltlcg/sessions"], "VOLUME %r" % vols)
open(work + "/user", "w").write(user)
open(work + "/workdir", "w").write(cfg.get("WorkingDir") or "/")
open(work + "/entrypoint", "w").write("\n".join(entry) + "\n")
open(work + "/healthcheck", "w").write("\n".join(test[1:]) + "\n")
open(work + "/env", "w").write("\n".join(cfg.get("Env") or []) + "\n")
print("user %s, workdir %s, healthcheck %s every %ss, entrypoint %s, expose %s, volume %s" % (
    user, cfg.get("WorkingDir"), " ".join(test[1:]), hc.get("Interval", 0) / 1e9, " ".join(entry),
    " ".join(ports), " ".join(vols)))
PY
echo "image size: $(podman image inspect --format '{{.Size}}' "$image" | awk '{printf "%.0f MB", $1/1e6}')" \
  "(base $(podman image inspect --format '{{.Size}}' "$base" | awk '{printf "%.0f MB", $1/1e6}'))"

root=$(podman image mount "$image")
say "image mounted at $root"
user=$(<"$work/user")  # NAME, UID, NAME:GROUP or UID:GID
chroot "$root" id "${user%%:*}" >/dev/null 2>&1 || fail "user ${user%%:*} is not in the image's /etc/passwd"
chroot "$root" id -u "${user%%:*}" >"$work/uid"
if [[ "$user" == *:* ]]; then
  group=${user#*:}
  if [[ "$group" =~ ^[0-9]+$ ]]; then echo "$group" >"$work/gid"
  else chroot "$root" getent group "$group" | cut -d: -f3 >"$work/gid"; fi
else
  chroot "$root" id -g "$user" >"$work/gid"
fi
echo "runtime user: USER $user = $(chroot "$root" id "${user%%:*}")"
[[ "$(<"$work/uid")" == 10001 && "$(<"$work/gid")" == 10001 ]] \
  || fail "runtime uid:gid is $(<"$work/uid"):$(<"$work/gid"), not 10001:10001"

for b in ltlcg ltlcg-server ltlcg-mock-llm; do
  [[ -x "$root/usr/local/bin/$b" ]] || fail "/usr/local/bin/$b missing from the image"
  if chroot "$root" ldd "/usr/local/bin/$b" | grep 'not found'; then
    fail "$b: shared libraries missing from the runtime image (deploy/install-deps.sh --runtime)"
  fi
done
echo "shared libraries: all resolve for ltlcg, ltlcg-server, ltlcg-mock-llm"
chroot "$root" /usr/local/bin/ltlcg-server --help >"$work/server-help.txt" 2>&1 || true

say "compose file (parsed: podman-compose 1.0.3 has no 'config' subcommand)"
python3 - deploy/docker-compose.yml "$image" "$root" "$work" <<'PY'
import json, os, re, sys, yaml
path, image, root, work = sys.argv[1:5]
here = os.path.dirname(os.path.abspath(path))
c = yaml.safe_load(open(path))
errors = []
def need(ok, what):
    if not ok:
        errors.append(what)
s = c.get("services") or {}
need(set(s) == {"ltlcg-server", "prometheus", "mock-llm"}, "services are %s" % sorted(s))
srv, prom, mock = s.get("ltlcg-server", {}), s.get("prometheus", {}), s.get("mock-llm", {})
inspect = json.load(open(work + "/inspect.json"))[0]["Config"]
cmd = (inspect.get("Entrypoint") or []) + (inspect.get("Cmd") or [])

# The server: built from this repo's Dockerfile into the image checked here.
b = srv.get("build", {})
ctx = os.path.normpath(os.path.join(here, b.get("context", ".")))
need(os.path.isfile(os.path.join(ctx, b.get("dockerfile", "Dockerfile"))), "ltlcg-server: build context %s has no Dockerfile" % ctx)
need(os.path.isfile(os.path.join(ctx, "deploy/install-deps.sh")), "ltlcg-server: build context is not the repo root")
need(srv.get("image") == image, "ltlcg-server: image %r, not %s" % (srv.get("image"), image))
def listen_port(flag):
    for a in cmd:
        if a.startswith("--%s=" % flag):
            return a.rsplit(":", 1)[1]
published = {str(p).split(":")[-1]: str(p) for p in srv.get("ports", [])}
for flag in ("listen", "metrics_listen"):
    port = listen_port(flag)
    need(port is not None, "image CMD has no --%s" % flag)
    need(port in published, "ltlcg-server: port %s (--%s in the image CMD) not published: %s" % (port, flag, srv.get("ports")))
    need("%s/tcp" % port in inspect.get("ExposedPorts", {}), "port %s not EXPOSEd" % port)
# The sessions volume: a named volume on the image's VOLUME, which is the CMD's --session_dir.
vols = srv.get("volumes", [])
sess = [v for v in vols if isinstance(v, str) and v.split(":")[0] == "sessions"]
need(len(sess) == 1, "ltlcg-server: no 'sessions:' volume in %s" % vols)
if sess:
    target = sess[0].split(":")[1]
    need(target in (inspect.get("Volumes") or {}), "sessions volume on %s, image VOLUME is %s" % (target, list(inspect.get("Volumes") or {})))
    need("--session_dir=%s" % target in cmd, "sessions volume on %s, but the CMD's --session_dir differs: %s" % (target, cmd))
need("sessions" in (c.get("volumes") or {}), "top-level volumes lacks 'sessions'")
# Environment: OPENAI_API_KEY passes through from the caller; every LTLCG_ variable is a flag.
env = srv.get("environment") or {}
if isinstance(env, list):
    env = dict(e.split("=", 1) if "=" in e else (e, None) for e in env)
key = env.get("OPENAI_API_KEY", "missing")
need(key is None or re.fullmatch(r"\$\{OPENAI_API_KEY(:?-[^}]*)?\}", str(key)),
     "OPENAI_API_KEY does not pass through from the caller: %r" % key)
flags = set(re.findall(r"<- \$(LTLCG_[A-Z0-9_]+)", open(work + "/server-help.txt").read()))
need(flags, "ltlcg-server --help lists no LTLCG_ variables")
for k in env:
    need(not k.startswith("LTLCG_") or k in flags, "ltlcg-server: %s is no ltlcg-server flag variable" % k)
for k in ("LTLCG_LLM_URL", "LTLCG_LLM_MODEL"):
    need(k in env, "ltlcg-server: %s not configurable from the caller" % k)
# The caller's values as compose would substitute them for the offline profile (host names of
# the compose network become 127.0.0.1: the check runs everything in one network namespace).
offline = {"LTLCG_LLM_URL": "http://mock-llm:8080/v1", "LTLCG_LLM_MODEL": "mock"}
def subst(v):
    def one(m):
        name, default = m.group(1), m.group(3) or ""
        return offline.get(name, os.environ.get(name, default) if name != "OPENAI_API_KEY" else "")
    return re.sub(r"\$\{([A-Z0-9_]+)(:?-([^}]*))?\}", one, str(v))
composeenv = ["%s=%s" % (k, subst(v).replace("mock-llm:", "127.0.0.1:")) for k, v in env.items() if v is not None]
open(work + "/compose-env", "w").write("\n".join(composeenv) + "\n")

# Prometheus scrapes the server's metrics port by its service name.
need(str(prom.get("image", "")).count(":") >= 1, "prometheus: image %r is not pinned" % prom.get("image"))
need("ltlcg-server" in (prom.get("depends_on") or []), "prometheus: does not depend on ltlcg-server")
pv = [v for v in prom.get("volumes", []) if "/etc/prometheus/prometheus.yml" in v]
need(len(pv) == 1, "prometheus: no prometheus.yml mounted")
if pv:
    pfile = os.path.join(here, pv[0].split(":")[0])
    need(os.path.isfile(pfile), "prometheus: %s missing" % pfile)
    if os.path.isfile(pfile):
        p = yaml.safe_load(open(pfile))
        targets = [t for sc in p.get("scrape_configs", []) for st in sc.get("static_configs", []) for t in st.get("targets", [])]
        need("ltlcg-server:%s" % listen_port("metrics_listen") in targets, "prometheus.yml scrapes %s" % targets)

# The offline profile: the same image, ltlcg-mock-llm on the demo fixtures, on the port the
# README's LTLCG_LLM_URL names.
need("offline" in (mock.get("profiles") or []), "mock-llm: not in the 'offline' profile")
need(mock.get("image") == image, "mock-llm: image %r, not %s" % (mock.get("image"), image))
need(mock.get("build", b) == b, "mock-llm: builds differently from ltlcg-server: %r" % mock.get("build"))
margv = (mock.get("entrypoint") or []) + (mock.get("command") or [])
need(margv[:1] == ["ltlcg-mock-llm"] and os.path.exists(os.path.join(root, "usr/local/bin/ltlcg-mock-llm")), "mock-llm: entrypoint %r" % margv[:1])
def arg(name):
    return margv[margv.index(name) + 1] if name in margv else None
fx = arg("--fixtures")
need(fx is not None and os.path.isfile(os.path.join(root, fx.lstrip("/"))), "mock-llm: fixtures %s not in the image" % fx)
need(arg("--bind") == "0.0.0.0", "mock-llm: must --bind 0.0.0.0 to be reachable from the server container")
readme = open(os.path.join(ctx, "README.md")).read()
need("LTLCG_LLM_URL=http://mock-llm:%s/v1" % arg("--port") in readme, "README's offline LTLCG_LLM_URL does not name mock-llm:%s" % arg("--port"))
need("--profile offline" in readme, "README lacks the --profile offline command")
for name, svc in s.items():
    for d in svc.get("depends_on") or []:
        need(d in s, "%s depends on unknown service %s" % (name, d))
        need(not s[d].get("profiles") or set(s[d]["profiles"]) <= set(svc.get("profiles") or []), "%s depends on %s of another profile" % (name, d))
open(work + "/mock-llm", "w").write("\n".join(margv) + "\n")
if errors:
    sys.exit("check-image: FAIL: compose:\n  " + "\n  ".join(errors))
print("compose: ok (services %s; offline profile: %s)" % (", ".join(sorted(s)), " ".join(margv)))
PY

if podman-compose -h 2>/dev/null | grep -qw config; then  # newer podman-compose: its own view too
  podman-compose -f deploy/docker-compose.yml config >/dev/null || fail "podman-compose config"
  echo "podman-compose config: ok"
fi

mkdir -p "$work/sessions"
chown "$(<"$work/uid"):$(<"$work/gid")" "$work/sessions"
unshare --mount --net --pid --fork --kill-child --mount-proc "$repo/deploy/check-image.sh" --inside "$root" "$work" \
  || fail "the image did not run (see above)"
echo "check-image: OK"
