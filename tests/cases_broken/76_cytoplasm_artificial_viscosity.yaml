# expect: cytoplasm needs a laminar viscosity
dimension: 3
domain: {min: [0, -6 um, 0], max: [16 um, 6 um, 12 um], periodic: [x, z]}
walls: [{side: y_min, velocity: [-6 mm/s, 0, 0]}, {side: y_max, velocity: [6 mm/s, 0, 0]}]
particles: {spacing: 1 um, smoothing_ratio: 1.3, kernel: wendland_c2}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}
methods: {viscosity: artificial}
time: {end: 1 ms}
cell: {vertices: 252, interior: cytoplasm}
cells: {at: [{center: [8 um, 0, 6 um], axis: [1, 1, 0]}]}
