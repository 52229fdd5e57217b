params:
  a: 0.0833374
  b: 0.039646
  c: 1.0086198472694665
training:
- r1.5-lnb-f0.50-reduced
fitted:
- c
frozen_from_measurement:
- a
- b
objective: sum over training scenes and species of the mean squared ycom change error
  / h^2
ycom_change_rms_error: 0.013247826385710938
evaluations: 30
converged: true
