#!/usr/bin/env bash
# Regenerates include/cinecam.h from src/ffi.rs with cbindgen.
set -euo pipefail
cd "$(dirname "$0")/.."
CINECAM_BLESS=1 cargo test --quiet -p cinecam --test header
echo "wrote include/cinecam.h"
