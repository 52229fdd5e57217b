params:
  a: 0.0833374
  b: 0.039646
  c: 0.5833502547709503
  k: -0.9761497296176784
closures: paper
form: asymmetric
training:
- r1.5-lnb-f0.50-reduced
- steady-r2-mixed-f0.50-h14
- steady-r3-mixed-f0.50-h16
fitted:
- c
- k
frozen_from_measurement:
- a
- b
objective: sum over training scenes and species of the mean squared ycom change error
  / h^2
ycom_change_rms_error: 0.02099765032125722
evaluations: 7
converged: true
uncertainty:
  c:
    std_curvature: 0.003570506499047082
    std_jackknife: 0.056360117328616476
  k:
    std_curvature: 0.004180741603483143
    std_jackknife: 0.09977440579860097
  leave_one_out:
    r1.5-lnb-f0.50-reduced:
      c: 0.5448818467808492
      k: -0.9899999999983435
    steady-r2-mixed-f0.50-h14:
      c: 0.5915688429020334
      k: -0.9899995396389762
    steady-r3-mixed-f0.50-h16:
      c: 0.6424701066216509
      k: -0.8403381611212895
selection:
  rule: lowest leave-one-out cross-validation score within the training scenes (RMS
    of the left-out scene's ycom change error / h); held-back scenes never enter
  cv_score:
    paper: 0.03294822575528542
    asymmetric: 0.023622983526420466
    size_ratio: 0.02380291023971074
    packing_drag: 0.03944304578766355
    surface_bounded: 0.04723837615465637
    asymmetric+size_ratio: 0.02779966491215151
provenance:
  training_dem:
    r1.5-lnb-f0.50-reduced:
      run: results/validation/dem/r1.5-lnb-f0.50-reduced/run.json
      seed: 1
      box:
      - 10.0
      - 10.0
      spheres: 1663
      t_end: 1000.0
      lammps_version: 22 Jul 2025 - Update 4
      profiles_sha256: 1c2477a17589270799bcf5f667b39f904885f16cdadbc7e0f219c26581a93fd0
      timeseries_sha256: 30c82679c033051aec0057c14e588458150bf46f44ac2a1c3617c2d58dce981b
    steady-r2-mixed-f0.50-h14:
      run: results/validation/dem/steady-r2-mixed-f0.50-h14/run.json
      seed: 1
      box:
      - 10.0
      - 10.0
      spheres: 843
      t_end: 2400.0
      lammps_version: 22 Jul 2025 - Update 4
      profiles_sha256: fe78b8d778ec1c5ece90127fc88d667ba778a383f79991ef927f32465d5138c6
      timeseries_sha256: 63d704931d0ac78de3cd183c1571107c5efb11fcb0b3a45d57ebfbdf3b6a3ffe
    steady-r3-mixed-f0.50-h16:
      run: results/validation/dem/steady-r3-mixed-f0.50-h16/run.json
      seed: 1
      box:
      - 12.0
      - 12.0
      spheres: 1278
      t_end: 2000.0
      lammps_version: 22 Jul 2025 - Update 4
      profiles_sha256: 2d8163b1b8b85690b2afb558a0d80b918e99662f7948b4a8447cf70def81d77b
      timeseries_sha256: d64a450308d684c4b7be440855c577e9408e300333d06a316ab6415a007e663e
  measured:
    table: results/validation/rheology_fit.csv
    table_sha256: 34bd1d0a2f9eab9f9877169cafabd008067cfc7d53c57605789bcc95df4d58ec
    layers:
    - mono-theta21
    - mono-theta22
    - mono-theta23
    - mono-theta24
    - mono-theta25
    - mono-theta26
    - mono-theta27
    - mono-theta28
    a:
      std_error: 0.0139657
      n_points: 201
      angles_deg: 21 22 23 24 25 26 27 28
    b:
      std_error: 0.00121491
      n_points: 86
      angles_deg: 22 23 24 25 26 27 28
  date: '2026-12-16T22:11:39Z'
  commit: d1bb244585d45c664871a2a57ba4c7779dff7927
