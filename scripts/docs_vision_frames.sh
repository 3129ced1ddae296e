#!/usr/bin/env bash
# Renders the overhead camera's view of the kitchen as an industrial-profile
# draw lights and colours it, with the camera's exposure and read noise, and
# the detector's overlay on one, into docs/vision/: the frames the README
# shows. Usage: scripts/docs_vision_frames.sh
set -euo pipefail
cd "$(dirname "$0")/.."
spatula=build/release/spatula
mkdir -p docs/vision
"$spatula" render --realism industrial --seed 3 --burger 0.70,-0.20 --out docs/vision/industrial_seed3.png
"$spatula" detect --realism industrial --seed 3 --burger 0.70,-0.20 --overlay docs/vision/detection_seed3.png
