description: SSR step count and bisection refinement, against ray-traced mirror reflections
pipeline: ssr_compute
scene: mirror
size: 1920x1080
sweeps: {ssr.steps: [8, 16, 32, 64, 128], ssr.refine: [0, 3, 6]}
references: [oracle-reflection]
passes: [ssr, ssr_apply]
