# womersley_open_channel_2d.yaml with its sine inflow given as a table
# (womersley_sine_waveform.csv, 128 rows): the tabulated-waveform path (the table's mean and 24
# harmonics by quadrature of its linear interpolation, each harmonic with its own Womersley profile
# at alpha sqrt(n), the monitor's least-squares fit of all 24 harmonics over the last period)
# against Womersley's solution, with the sine row's tolerances; the extra row compares the fitted
# gradient over the period with the sum of every harmonic's Womersley gradient (RMS over its swing).
# A waveform of several harmonics is not yet held to these tolerances (docs/open_boundaries.md).
name: womersley_open_waveform_2d
dimension: 2
vessel:
  shape: channel
  radius: 1.07047 mm        # h
  length: 4.28188 mm        # 4 h
particles:
  spacing: 53.5235 um       # h/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
open_boundaries:
  axis: x
  inlet:
    profile: womersley
    waveform: womersley_sine_waveform.csv   # 0.2 mm/s sin(omega t), Re = 0.43
    period: 0.8 s
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
time:
  end: 4 s                  # 5 periods
output:
  interval: 0.1 s
validation:
  type: womersley_open
  tolerance: 0.02           # the periodic row's 2 % amplitude target
  phase_tolerance: 2 deg
  quick:
    particles.spacing: 107.047 um  # h/10
