params:
  a: 0.040868
  c: 0.9067893028964704
training:
- r1.5-lnb-f0.50-reduced
fitted:
- c
frozen_from_measurement:
- a
objective: sum over training scenes and species of the mean squared ycom change error
  / h^2
ycom_change_rms_error: 0.011039711142351551
evaluations: 30
converged: true
