#!/usr/bin/env bash
# Installs tests/mcap's pinned npm packages (package-lock.json, `npm ci`) into DIR beside a
# copy of check_mcap.mjs, once per lock file: the CTest fixture of the MCAP reader test.
#   npm_setup.sh NPM SOURCE_DIR DIR
set -euo pipefail
npm=$1 src=$2 dir=$3
mkdir -p "$dir"
cp "$src/check_mcap.mjs" "$dir/"
if [[ -d $dir/node_modules ]] && cmp -s "$src/package-lock.json" "$dir/package-lock.json"; then
  echo "npm packages of tests/mcap already installed in $dir"
  exit 0
fi
rm -f "$dir/package-lock.json"
cp "$src/package.json" "$dir/"
if ! (cd "$dir" && cp "$src/package-lock.json" . && "$npm" ci --no-audit --no-fund); then
  rm -f "$dir/package-lock.json"
  echo "error: 'npm ci' failed in $dir: the MCAP reader test (tests/mcap) needs the npm" \
       "registry to install @mcap/core and @foxglove/rosmsg2-serialization" >&2
  exit 1
fi
