#!/usr/bin/env bash
# Build the browser site into web/dist/: index.html, the .wasm and its JS
# bridge, nothing fetched from other hosts. Needs the wasm32 target (added
# here) and installs the wasm-bindgen CLI pinned to the crate's version.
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
# fallback was 2 MB of the 7.8 MB module, the simd128 versions are a fraction
# of it (7.83 -> 5.85 MiB; docs/BENCHMARKS.md). Every browser with WebGPU or
# WebGL2 that we target has had Wasm SIMD since 2021-2023 (Chrome 91,
# Firefox 89, Safari 16.4). Set here rather than in .cargo/config.toml so it
# reaches only the browser build, and appended so a caller's RUSTFLAGS stay.
export RUSTFLAGS="${RUSTFLAGS:+$RUSTFLAGS }-C target-feature=+simd128"
cargo build -p motioncone-web --target wasm32-unknown-unknown --profile web
rm -rf web/dist
mkdir -p web/dist
wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section --out-dir web/dist \
  target/wasm32-unknown-unknown/web/motioncone_web.wasm
# No wasm-opt: Debian's binaryen (108) rewrites the module's reference-type
# table so that the wasm-bindgen glue fails at start ("WebAssembly.Table.set():
# Argument 1 is invalid"); measured 2026-12-13, see docs/BENCHMARKS.md.
cp web/index.html web/dist/
raw=$(stat -c %s web/dist/motioncone_web_bg.wasm)
gz=$(gzip -9 -c web/dist/motioncone_web_bg.wasm | wc -c)
echo "web/dist ready: motioncone_web_bg.wasm $((raw / 1024)) KiB raw, $((gz / 1024)) KiB gzipped" >&2
