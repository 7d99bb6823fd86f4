#!/usr/bin/env bash
# Build the browser site into web/dist/: index.html, the .wasm and its JS
# bridge, nothing fetched from other hosts. Needs the wasm32 target (added
# here) and Debian's binaryen (wasm-opt; .ci/run installs it), and installs
# the wasm-bindgen CLI pinned to the crate's version.
set -euo pipefail
cd "$(dirname "$0")/.."

BINDGEN_VERSION=$(sed -n 's/^wasm-bindgen = "=\(.*\)"/\1/p' web/Cargo.toml)
rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true
if [ "$(wasm-bindgen --version 2>/dev/null | cut -d' ' -f2)" != "$BINDGEN_VERSION" ]; then
  echo "installing wasm-bindgen-cli $BINDGEN_VERSION" >&2
  # Not --locked: its lock file pins a webpki-roots release crates.io no
  # longer serves. --debug: it compiles in a fraction of the time, and a
  # debug wasm-bindgen still processes our module in seconds.
  cargo install --debug --quiet wasm-bindgen-cli --version "$BINDGEN_VERSION"
fi

# +simd128: egui 0.37 rasterizes glyphs with vello_cpu, whose fearless_simd
# kernels fall back to scalar emulation of 128-bit vectors without it; that
# fallback was 2 MB of the 8.0 MB module, the simd128 versions are a fraction
# of it (8.02 -> 5.99 MB; docs/BENCHMARKS.md). Every browser with WebGPU or
# WebGL2 that we target has had Wasm SIMD since 2021-2023 (Chrome 91,
# Firefox 89, Safari 16.4). Set here rather than in .cargo/config.toml so it
# reaches only the browser build, and appended so a caller's RUSTFLAGS stay.
export RUSTFLAGS="${RUSTFLAGS:+$RUSTFLAGS }-C target-feature=+simd128"
cargo build -p motioncone-web --target wasm32-unknown-unknown --profile web
# wasm-opt -Oz takes the module another 0.6 MB down (5.99 -> 5.34 MB), which
# leaves room under the 6 MB budget. It must be Debian's binaryen (the one
# .ci/run installs; version 108), so the path is fixed. It runs on cargo's
# output, before wasm-bindgen: run after it, binaryen 108's -Oz points the
# `__wbindgen_externrefs` export at the funcref table, and the glue fails at
# start with "WebAssembly.Table.set(): Argument 1 is invalid for table"
# (measured 2026-12-13, docs/BENCHMARKS.md). The feature flags are the ones
# rustc's wasm32 target enables, plus the simd128 set above.
WASM_OPT=/usr/bin/wasm-opt
if [ ! -x "$WASM_OPT" ]; then
  echo "web/build.sh: $WASM_OPT not found; install Debian's binaryen (apt-get install binaryen)" >&2
  exit 1
fi
out="${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/web"
"$WASM_OPT" -Oz --enable-simd --enable-reference-types --enable-bulk-memory \
  --enable-nontrapping-float-to-int --enable-multivalue --enable-sign-ext --enable-mutable-globals \
  "$out/motioncone_web.wasm" -o "$out/motioncone_web.opt.wasm"
rm -rf web/dist
mkdir -p web/dist
wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section \
  --out-name motioncone_web --out-dir web/dist "$out/motioncone_web.opt.wasm"
cp web/index.html web/dist/
raw=$(stat -c %s web/dist/motioncone_web_bg.wasm)
gz=$(gzip -9 -c web/dist/motioncone_web_bg.wasm | wc -c)
echo "web/dist ready: motioncone_web_bg.wasm $((raw / 1024)) KiB raw, $((gz / 1024)) KiB gzipped" >&2
