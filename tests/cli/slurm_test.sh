#!/usr/bin/env bash
# A sweep as a Slurm job array, for real, on a one-node cluster this test
# starts and stops: munged, slurmctld and slurmd with their own key, config,
# ports, state and logs in a temporary folder (nothing of the machine's own
# Slurm or munge is used or touched). Submits 2 scenes x 2 values as a 2-task
# array through scripts/slurm/submit --wait, then checks summary.csv, each
# variant's frames and the contact sheet.
#   slurm_test.sh PROGRAM WORKDIR
# Exit 77 (skipped) when not root or the Slurm/munge packages are missing.
set -euo pipefail
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

[ "$(id -u)" -eq 0 ] || {
  echo "skipped: the daemons run as root here (SlurmUser=root); run as root"
  exit 77
}
for tool in munged slurmctld slurmd sbatch squeue sinfo python3; do
  command -v "$tool" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin command -v "$tool" >/dev/null 2>&1 || {
    echo "skipped: $tool is missing (bash scripts/setup.sh installs munge, slurmctld, slurmd, slurm-client)"
    exit 77
  }
done
export PATH=$PATH:/usr/sbin
command -v montage >/dev/null || {
  echo "skipped: ImageMagick's montage is missing (bash scripts/setup.sh installs imagemagick)"
  exit 77
}

started=$SECONDS
out=""
tmp=$(mktemp -d /tmp/liondance-slurm.XXXXXX)
pids=()
stop() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap stop EXIT
logs() {
  for f in "$tmp"/*.log ${out:+"$out"/slurm/*.out}; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
  done
  return 0
}
die() {
  echo "FAIL: $*"
  logs
  exit 1
}

# munge: a key of our own, our own socket (slurm.conf's AuthInfo names it).
mkdir -m 711 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged -F --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/seed" >"$tmp/munged.stderr.log" 2>&1 &
pids+=($!)

# Two free ports, so that this cluster meets no other.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=liondance-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

for _ in $(seq 50); do [ -S "$tmp/munge/socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/socket" ] || die "munged did not start"
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.stderr.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.stderr.log" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 100); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || die "the node is not idle after 20 s (sinfo: ${state:-no answer})"
echo "cluster up in $((SECONDS - started)) s"

# The sweep: 2 scenes x 2 values, tiny renders of 2 frames, 2 array tasks.
rm -rf "$work"
mkdir -p "$work"
out=$work/out
cat >"$work/sweep.json" <<EOF
{"scenes": ["$root/scenes/default.json", "$root/scenes/grid.json"],
 "set": {"/moves/turn_threshold_deg": [30, 60]},
 "render": {"size": "64x36", "frames": "0-1"}}
EOF
LIONDANCE=$bin timeout 60 "$root/scripts/slurm/submit" "$work/sweep.json" "$out" --tasks 2 --wait ||
  die "submit --wait failed ($?)"

# Both array tasks ran, each its own half (--shard auto: round robin).
for task in 0 1; do
  log=$(ls "$out"/slurm/*_"$task".out 2>/dev/null) || die "no log of array task $task"
  ran=$(grep -cE '^v[0-9]+ found' "$log" || true)
  [ "$ran" -eq 2 ] || die "array task $task ran $ran variant(s), not 2"
done
python3 - "$out" <<'EOF' || die "the summary or frames are wrong"
import csv, os, struct, sys
out = sys.argv[1]
rows = list(csv.reader(open(os.path.join(out, "summary.csv"))))
assert rows[0] == ["variant", "scene", "overrides", "status", "moves", "walks", "jumps", "turns", "expanded",
                   "plan ms", "frames", "render s", "fps"], rows[0]
assert [r[0] for r in rows[1:]] == ["v0000", "v0001", "v0002", "v0003"], rows
for r in rows[1:]:
    assert r[3] == "found" and r[10] == "2", r
    for f in ("frame_0000.png", "frame_0001.png"):
        head = open(os.path.join(out, r[0], "frames", f), "rb").read(24)
        assert head[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", head[16:24]) == (64, 36), (r[0], f)
w, h = struct.unpack(">II", open(os.path.join(out, "contact.png"), "rb").read(24)[16:24])
assert w >= 4 * 64 and h >= 2 * 36, (w, h)
print("summary: 4 variants found, 2 frames each at 64x36; contact sheet %dx%d" % (w, h))
EOF
echo "passed in $((SECONDS - started)) s"
