#!/usr/bin/env bash
# Installs report.html's npm packages (tools/report-web/package.json, pinned by package-lock.json)
# into $MVSKEL_REPORT_NPM_DIR (default ~/.cache/mvskel/npm-report): three and uplot, which mvskel
# inlines into every report.html, and puppeteer-core, which drives Chromium in the browser test.
# Idempotent: a cache holding this very lock file is left alone. Never writes into the source tree.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
CACHE="${MVSKEL_REPORT_NPM_DIR:-$HOME/.cache/mvskel/npm-report}"
if [[ -d "$CACHE/node_modules/three" ]] && cmp -s "$HERE/package-lock.json" "$CACHE/package-lock.json"; then
  echo "report-web: npm packages in $CACHE are up to date"
  exit 0
fi
command -v npm >/dev/null || { echo "report-web: error: npm is not installed (tools/install-deps.sh)" >&2; exit 1; }
mkdir -p "$CACHE"
cp "$HERE/package.json" "$HERE/package-lock.json" "$CACHE/"
# --ignore-scripts: none of these packages needs an install script (puppeteer-core downloads no browser).
(cd "$CACHE" && npm ci --no-audit --no-fund --ignore-scripts --loglevel=error)
echo "report-web: installed $(cd "$CACHE" && ls node_modules | wc -l) npm packages into $CACHE"
