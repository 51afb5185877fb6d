# Sourced by the browser tests' run scripts after they set `here` (this
# folder): sets `chromium`, and exits 77, which ctest shows as skipped, with
# the reason, when chromium, node or the npm packages are missing.
chromium=${MAPFKC_CHROMIUM:-/usr/bin/chromium}

skip() {
  echo "SKIPPED: $* (make deps installs it)"
  exit 77
}
[ -x "$chromium" ] || skip "no chromium at $chromium"
command -v node >/dev/null || skip "node is not installed"
[ -f "$here/node_modules/puppeteer-core/package.json" ] ||
  skip "puppeteer-core is not in tests/browser/node_modules: npm ci has not run"
