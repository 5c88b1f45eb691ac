#!/usr/bin/env bash
# bench_linsolve.sh — the KLU vs CHOLMOD table of BENCHMARKS.md (issue 3).
# Usage: tests/bench/bench_linsolve.sh BUILD_DIR [SIZES...]   (default sizes 1000 10000 50000)
# One process per backend and size, so that peak RSS is per backend.  KLU runs up to
# 10^4 nodes only (at 5·10^4 it would take hours and > 10 GB: toolchain.md).
set -euo pipefail
build=${1:?build dir}
shift || true
sizes=${*:-1000 10000 50000}
bin=$build/bench/bench_linsolve
for nodes in 20 100 $sizes; do
  for backend in cholmod klu; do
    if [ "$backend" = klu ] && [ "$nodes" -gt 10000 ]; then
      echo "backend=klu nodes=$nodes skipped"
      continue
    fi
    "$bin" "$backend" "$nodes" metis delaunay
  done
done
# Ordering comparison at 10^3 nodes.
"$bin" cholmod 1000 amd delaunay
"$bin" klu 1000 amd delaunay
