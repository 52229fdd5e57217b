params:
  a: 0.0833374
  b: 0.039646
  c: 0.9914538195011606
closures: paper
training:
- r1.5-lnb-f0.50-reduced
fitted:
- c
frozen_from_measurement:
- a
- b
objective: sum over training scenes and species of the mean squared ycom change error
  / h^2
ycom_change_rms_error: 0.013428245074233465
evaluations: 28
converged: true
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
  date: '2026-12-16T17:18:53Z'
  commit: 0bac42934fa766df8034e386636ec13cfec55aa6-dirty
