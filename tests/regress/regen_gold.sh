#!/bin/bash
# regen_gold.sh BUILD_DIR [CTEST_REGEX] — rewrite the regression gold files (tests/regress/gold/)
# from the lasr of BUILD_DIR by running the regress tests in their update mode
# (LASR_UPDATE_GOLD=1): each test writes its gold from its first run, then checks the rest
# as usual.  The cracking-law tests also write gold/<name>.provenance (commit, working tree,
# build, date).  CTEST_REGEX defaults to all regress tests, e.g.
#   tests/regress/regen_gold.sh build '^regress\.test_mech_'
# BUILD_DIR must be configured from this source tree (the tests write into the build's
# source).  Regenerate from a clean checkout of a commit, and say in the commit that adds
# the new gold why the answers changed (tests/regress/README.md).
set -euo pipefail
build=${1:?usage: regen_gold.sh BUILD_DIR [CTEST_REGEX]}
regex=${2:-'^regress\.'}
here=$(cd "$(dirname "$0")/../.." && pwd)
src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")
if [ "$(cd "$src" && pwd)" != "$here" ]; then
  echo "regen_gold.sh: $build is configured from $src, not from $here" >&2
  exit 2
fi
if [ -n "$(git -C "$here" status --porcelain -- src models include CMakeLists.txt cmake 2>/dev/null)" ]; then
  echo "regen_gold.sh: warning: uncommitted changes in src/, models/, include/ or the CMake" \
       "files; the provenance files list them" >&2
fi
cmake --build "$build" -j2
LASR_UPDATE_GOLD=1 ctest --test-dir "$build" -R "$regex" --output-on-failure
git -C "$here" status --short -- tests/regress/gold
