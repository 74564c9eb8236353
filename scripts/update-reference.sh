#!/usr/bin/env bash
# Regenerates the generated pages of docs/reference/ from the code:
#   docs/reference/cli.md     every program's --help (and each subcommand's), run from BIN_DIR
#   docs/reference/api.md     the HTTP routes of services/gateway/openapi.json
#   docs/reference/schema.md  the tables and columns that db/migrations/*.sql build, in order
#   docs/reference/options.md the options, genes and indicators as the code declares them
#                             (evogait-sim schema --markdown)
#   idl/evogait_types.idl   the same options as DDS types (evogait-sim schema --idl)
#   scripts/update-reference.sh [--check] [BIN_DIR]   (default: build/bin; build it first)
# --check writes nothing and fails naming each stale page (the test suite runs it).
# The output depends only on those inputs (no clock, no host name, no absolute path), so the
# same inputs give the same bytes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
check=()
if [ "${1:-}" = "--check" ]; then check=(--check); shift; fi
bin="${1:-$root/build/bin}"
exec python3 "$root/scripts/update_reference.py" --root "$root" --bin "$bin" "${check[@]}"
