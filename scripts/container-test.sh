#!/usr/bin/env bash
# Builds the ctvsim container image with podman from a locally debootstrapped Debian bookworm base
# (only the Debian mirror is needed: no other registry), then runs `ctvsim --version` and a tiny
# campaign inside it as the non-root user.
#   scripts/container-test.sh [MIRROR]     (default http://deb.debian.org/debian); needs root for debootstrap
set -euo pipefail
cd "$(dirname "$0")/.."
mirror=${1:-http://deb.debian.org/debian}
scripts/install-debian-packages.sh podman debootstrap runc uidmap fuse-overlayfs

work=$(mktemp -d "${TMPDIR:-/tmp}/ctvsim-container.XXXXXX")
cleanup() { rm -rf "$work"; }
trap cleanup EXIT
# This machine: runc (crun may be missing), and explicit limits (the defaults exceed the sandbox's).
podman_run_opts=(--runtime runc --ulimit nofile=4096:4096 --ulimit nproc=4096:4096)

if ! podman image exists debian:bookworm-slim; then
  echo "container-test: debootstrap --variant=minbase bookworm from $mirror"
  debootstrap --variant=minbase bookworm "$work/rootfs" "$mirror" > "$work/debootstrap.log" 2>&1 \
    || { tail -20 "$work/debootstrap.log"; exit 1; }
  tar -C "$work/rootfs" -c . | podman import - debian:bookworm-slim > /dev/null
fi

echo "container-test: podman build"
podman build "${podman_run_opts[@]}" --build-arg JOBS="$(nproc)" -t localhost/ctvsim:test -f Dockerfile . \
  > "$work/build.log" 2>&1 || { tail -40 "$work/build.log"; exit 1; }

echo "container-test: ctvsim --version"
podman run --rm "${podman_run_opts[@]}" localhost/ctvsim:test --version
user=$(podman run --rm "${podman_run_opts[@]}" --entrypoint id localhost/ctvsim:test -u)
if [[ "$user" == "0" ]]; then
  echo "container-test: the image runs as root" >&2
  exit 1
fi

echo "container-test: a tiny campaign (the demo's vessel and landing, 2 headings x 2 runs of 60 s)"
mkdir -p "$work/input"
cat > "$work/input/tiny.json" <<'JSON'
{
  "schema": "ctvsim.campaign/1",
  "name": "container-tiny",
  "seed": 1,
  "site": {"water_depth_m": 14.0, "water_density_kg_m3": 1025.0, "gravity_m_s2": 9.81},
  "vessel": "/opt/ctvsim/campaigns/vessels/ctv25.json",
  "landing": "/opt/ctvsim/campaigns/landings/monopile6.json",
  "sea_states": [{"hs_m": 1.75, "tp_s": 11.3, "gamma": 3.3, "spreading_s": 10}],
  "headings_deg": [0, 90],
  "runs_per_case": 2,
  "simulation": {"duration_s": 60, "ramp_s": 10, "dt_s": 0.01, "radiation": "state_space", "memory_s": 60},
  "waves": {"energy_cut": 1e-3, "directions": 21, "random_amplitudes": false},
  "output": {"database": "/work/tiny.sqlite", "time_series": "worst", "time_series_dt_s": 0.5}
}
JSON
chmod -R a+rX "$work/input"
podman run --rm "${podman_run_opts[@]}" -v "$work/input:/input:ro" --entrypoint /bin/sh localhost/ctvsim:test -c \
  'ctvsim run /input/tiny.json --threads 2 --quiet && ctvsim report /work/tiny.sqlite --format table'
echo "container-test: ok"
