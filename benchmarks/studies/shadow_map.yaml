description: "shadow-map resolution x PCF width x bias, against ray-traced visibility of the sun (acne at bias 0, peter-panning at large bias)"
pipeline: shadows
scene: sunlit
size: 1920x1080
sweeps: {shadow.resolution: [256, 512, 1024, 2048, 4096], shadow.pcf: [1, 3, 5], shadow.bias: [0.0, 1.0, 4.0]}
references: [oracle-shadow]
passes: [shadow_maps.0, composition]
set: [shadow.slope_bias=0, shadow.constant_bias=0]   # the lookup bias alone: bias 0 shows the acne it prevents
