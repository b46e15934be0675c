# Image-based lighting with the prefiltered environment in a real cube map (its mip chain the roughness
# ladder): fragments/ibl_cube.yaml over pipelines/ibl.yaml. Matches ibl within the tolerance
# tests/test_ibl_cube.py states.
#   rgraph render ibl_cube sky_spheres -o ibl_cube.exr
version: 1
extends: ibl
include: [fragments/ibl_cube.yaml]
name: ibl_cube
description: pbr + shadow maps + IBL with the prefiltered environment as a cube map's mip chain.
