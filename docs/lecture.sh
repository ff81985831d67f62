#!/usr/bin/env bash
# Regenerates every picture of docs/lecture.md by running every `baft` command in it.
#   bash docs/lecture.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
mkdir -p docs/images
grep '^baft ' docs/lecture.md | while read -r line; do
  echo "  $line"
  # shellcheck disable=SC2086 # the command's words, as the page writes them
  target/release/baft ${line#baft }
done
