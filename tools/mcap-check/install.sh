#!/usr/bin/env bash
# Installs the independent MCAP reader the tests use (@mcap/core and @mcap/nodejs, pinned by
# package-lock.json beside this script) into $MVSKEL_NPM_DIR (default ~/.cache/mvskel/npm), once:
# a no-op when the cache already holds this lock file's packages. Tests never fetch at run time.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
dest="${MVSKEL_NPM_DIR:-$HOME/.cache/mvskel/npm}"
if [ -d "$dest/node_modules/@mcap/core" ] && cmp -s "$here/package-lock.json" "$dest/package-lock.json"; then
  echo "mcap-check: @mcap/core present in $dest"
  exit 0
fi
command -v npm >/dev/null || { echo "mcap-check: npm is not installed (Debian package npm)" >&2; exit 1; }
mkdir -p "$dest"
cp "$here/package.json" "$here/package-lock.json" "$dest/"
(cd "$dest" && npm ci --ignore-scripts --no-audit --no-fund --fetch-retries=1 --fetch-timeout=60000 >npm.log 2>&1) || {
  tail -n 5 "$dest/npm.log" >&2
  echo "mcap-check: npm could not install @mcap/core into $dest: is the npm registry reachable?" >&2
  exit 1
}
echo "mcap-check: installed @mcap/core into $dest"
