# The closure set 'calibrated' (continuum/parameters.py), the default of every model run.
# Copied by the workflow's rule package_closure_set from results/validation/calibration.yaml;
# do not edit: the validation campaign (workflow/config/validation.yaml) rewrites both.
calibration: results/validation/calibration.yaml
params:
  a: 0.0833374
  b: 0.039646
  c: 11.196073053626638
  k: 19.99999752306862
closures: paper
form: asymmetric
training:
- r1.5-lnb-f0.50-reduced
- steady-r2-mixed-f0.50-h14
- steady-r3-mixed-f0.50-h16
- steady-r2.25-lnb-f0.25-h14
- steady-r2.75-lnb-f0.75-h16
fitted:
- c
- k
frozen_from_measurement:
- a
- b
objective: sum over training scenes and species of the mean squared ycom change error
  / h^2
ycom_change_rms_error: 0.04255365941468078
evaluations: 13
converged: true
uncertainty:
  c:
    std_curvature: 0.9216063962560969
    std_jackknife: 1.3796210791108106
  k:
    std_curvature: 1.865122154065886
    std_jackknife: 0.019154470675629583
  leave_one_out:
    r1.5-lnb-f0.50-reduced:
      c: 11.536575819236587
      k: 19.999999995742854
    steady-r2-mixed-f0.50-h14:
      c: 11.223454928679491
      k: 19.999999293922034
    steady-r3-mixed-f0.50-h16:
      c: 10.994243678598451
      k: 19.999998404138918
    steady-r2.25-lnb-f0.25-h14:
      c: 9.988095393896865
      k: 19.997884043341738
    steady-r2.75-lnb-f0.75-h16:
      c: 12.07245021211223
      k: 19.975615097689133
selection:
  rule: fewest constants among the forms whose leave-one-out cross-validation score
    (RMS of the left-out scene's ycom change error / h) is within one standard error
    of the lowest, then the lowest score; held-back scenes never enter
  cv_score:
    paper: 0.0768810451083157
    asymmetric: 0.045721053430818545
    size_ratio: 0.09251248879282133
    packing_drag: 0.08253176117925266
    surface_bounded: 0.07313917556067712
    percolation: 0.06640300197914625
    asymmetric+size_ratio: 0.052209448091506856
    asymmetric+percolation: 0.04713605127632148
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
    steady-r2.25-lnb-f0.25-h14:
      run: results/validation/dem/steady-r2.25-lnb-f0.25-h14/run.json
      seed: 1
      box:
      - 12.0
      - 12.0
      spheres: 1664
      t_end: 1400.0
      lammps_version: 22 Jul 2025 - Update 4
      profiles_sha256: d8f551b5a2021189f2735df06d7751851e35ec99b040bf7ada8de3d8984949fe
      timeseries_sha256: 184128983ef2dd6640a8d9c9d835e0a8a8743e25acdd75974f2fbbf8e8e98b38
    steady-r2.75-lnb-f0.75-h16:
      run: results/validation/dem/steady-r2.75-lnb-f0.75-h16/run.json
      seed: 1
      box:
      - 12.0
      - 12.0
      spheres: 705
      t_end: 2400.0
      lammps_version: 22 Jul 2025 - Update 4
      profiles_sha256: 57529d1003a5212623821123cd80a75ef90be7618b797544ec118897a1498b42
      timeseries_sha256: 8bf5ecb085cb3e0a2eb333e1162e67d4a475198c6de1aa33cf1fd48824c161a3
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
  date: '2026-12-17T00:13:35Z'
  commit: 4ed72a37caeac1c10b229c3cb6704efec77ace08-dirty
