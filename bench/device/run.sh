#!/bin/bash
# On the device machine (run with carry [".device"]): unpack node and the Vulkan loader, point the
# loader at the NVIDIA driver, run the bundled step benchmark, leave its JSON in $OUT.
# Counts: $1 (default 32768,262144,1048576). Locally (SwiftShader) it runs too, for a check.
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)/.device"
out="${OUT:-/tmp}"
bin="$(mktemp -d)"
xz -dc "$here/node.xz" > "$bin/node" && chmod +x "$bin/node"
if ! ldconfig -p | grep -q libvulkan.so.1; then
  for f in "$here"/debs/*.deb; do dpkg -x "$f" "$bin/root"; done
  export LD_LIBRARY_PATH="$bin/root/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
fi
nvidia=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
if [ -z "${VK_ICD_FILENAMES:-}" ] && [ -f "$nvidia" ]; then export VK_DRIVER_FILES="$nvidia"; fi
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>/dev/null || true
"$bin/node" --version
"$bin/node" "$here/step.mjs" "$out/step-device.json" "${1:-32768,262144,1048576}"
