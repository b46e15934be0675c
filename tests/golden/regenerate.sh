#!/usr/bin/env bash
# Regenerate every golden EXR (run from the project root, inside the venv):  bash tests/golden/regenerate.sh
# Goldens are compared with tolerances (rgraph compare), never bit-exact; regenerate only for an intended change.
set -euo pipefail
cd "$(dirname "$0")/../.."
rgraph render deferred default -o tests/golden/deferred_default.exr --size 320x180 -q
rgraph render pbr pbr_spheres -o tests/golden/pbr_spheres.exr --size 320x240 -q
rgraph render ssao corner -o tests/golden/ssao_corner.exr --size 320x240 --aov ao -q
rgraph render dssao cornell -o tests/golden/dssao_cornell.exr --size 256x256 --aov bounce -q
rgraph render ssr mirror -o tests/golden/ssr_mirror.exr --size 320x180 --aov reflection -q
rgraph render examples/fog/fog.yaml default -o tests/golden/fog_default.exr --size 160x90 --aov fog -q
rgraph render examples/shadow_map/shadow_map.yaml sunlit -o tests/golden/shadow_map_sunlit.exr --size 240x135 --aov visibility -q
rgraph render examples/bloom/bloom.yaml pbr_spheres -o tests/golden/bloom_pbr_spheres.exr --size 240x135 --aov bloom -q
rgraph render examples/tutorial_ssao/tutorial_ssao.yaml corner -o tests/golden/tutorial_ssao_corner.exr --size 240x135 --aov ao -q
echo "goldens written to tests/golden/"
