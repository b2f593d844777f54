description: "Method I: ALOS guidance + backstepping sliding-mode control, no disturbance observer"
guidance:
  type: alos             # eqs 11, 12, 16
  k_alpha: 0.5
  k_beta: 0.5
  k_ct: 1.0
  k_cu: 1.0
controller:
  type: backstepping     # eqs 15, 20-35; the other gains take SPEC §6's shared defaults
  observer: false        # every tau_hat = 0; the sliding term stays (SPEC §5)
variants:
  frame: standard        # R1 of eq 8: standard | paper-eq8
  sgn: tanh              # sgn(x) ~ tanh(x/epsilon) | sign
