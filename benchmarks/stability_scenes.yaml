# Stability suite of the continuum solver (benchmarks/stability.py). Each case is the
# reference case (base) with the listed changes; `continuum` entries are merged.
base:
  name: stab-reference
  size_ratio: 1.5
  f_large: 0.5
  angle_deg: 25
  layer_height: 24
  initial: lnb
  t_end: 6000
  output_every: 100
  continuum: {cells: 200, average: false, wall_limit_s: 120}
cases:
  - {case: reference, what: "r 1.5, f 0.5, LNB, 25 deg, 24 d"}
  - {case: r3, what: "size ratio 3", size_ratio: 3.0}
  - {case: f0.01, what: "f_L^T = 0.01 (LNB: a thin large layer)", f_large: 0.01}
  - {case: f0.99, what: "f_L^T = 0.99 (LNB: a thin small layer)", f_large: 0.99}
  - {case: theta15, what: "15 deg, below yield (at rest)", angle_deg: 15}
  - {case: theta20.5, what: "20.5 deg, just above yield (20.16)", angle_deg: 20.5}
  - {case: theta22, what: "22 deg, slow flow", angle_deg: 22}
  - {case: theta30, what: "30 deg, fast flow", angle_deg: 30}
  - {case: theta35, what: "35 deg, near the friction limit", angle_deg: 35}
  - {case: theta40, what: "40 deg, above the friction limit (no steady state)", angle_deg: 40}
  - {case: h5, what: "thin layer, 5 d", layer_height: 5}
  - {case: h100, what: "thick layer, 100 d", layer_height: 100}
  - {case: b/10, what: "b = 0.004 (sharp fronts)", params: {b: 0.004}}
  - {case: b/100, what: "b = 0.0004 (very sharp fronts)", params: {b: 0.0004}}
  - {case: step-LSLS, what: "four pure layers, discontinuous", initial: LSLS}
  - {case: step-SLS, what: "small sandwiched between large, discontinuous", initial: SLS}
  - {case: step-SNB, what: "small near base (stable arrangement)", initial: snb}
  - {case: t1e5, what: "long horizon t = 1e5", t_end: 100000, output_every: 2000}
  - {case: cells2000, what: "2000 cells", continuum: {cells: 2000}}
