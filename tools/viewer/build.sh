#!/bin/sh
# Build the viewer bundle that glpose ships as package data (so `pip install` needs no npm):
#   glpose/viewer/viewer.bundle.js  src/viewer.js + three.js (GLTFLoader, OrbitControls),
#                                   one minified IIFE, tree-shaken by esbuild
#   glpose/viewer/THREE_LICENSE     three.js's MIT licence, shipped beside the bundle
# Versions are pinned in package.json and package-lock.json. Run after changing either, or
# src/viewer.js, and commit both outputs. Needs node and npm (the npm registry).
set -eu
cd "$(dirname "$0")"
OUT=../../glpose/viewer
npm ci --no-audit --no-fund
THREE_VERSION=$(node -p "require('./node_modules/three/package.json').version")
npx esbuild src/viewer.js --bundle --minify --format=iife --target=es2020 \
  --legal-comments=none \
  --banner:js="/* glpose viewer bundle: three.js $THREE_VERSION (MIT licence, see THREE_LICENSE) */" \
  --outfile="$OUT/viewer.bundle.js"
cp node_modules/three/LICENSE "$OUT/THREE_LICENSE"
# The bundle is inlined into a <script> element: it must not close it.
if grep -qi '</script' "$OUT/viewer.bundle.js"; then
  echo "build.sh: the bundle contains '</script' and cannot be inlined" >&2
  exit 1
fi
wc -c "$OUT/viewer.bundle.js"
