# Sourced by the test scripts: skip_or_fail MESSAGE exits 77 (ctest's "skipped") where a developer
# runs a subset by hand, and 1 (failed) under CI=true or POLYVIEW_REQUIRE_DATA=1 (scripts/test.sh
# sets it), so a suite without the data or tools setup.sh installs cannot pass by skipping. Only
# for what setup.sh provides; a missing capability of the machine (root, mount) stays a skip.
skip_or_fail() {
  if [ "${CI:-}" = true ] || [ "${POLYVIEW_REQUIRE_DATA:-}" = 1 ]; then
    echo "FAIL: $* (required: CI=true or POLYVIEW_REQUIRE_DATA=1)"
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}
