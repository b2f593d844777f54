description: "Method IV (proposed): ALOS guidance + NDO-based backstepping sliding-mode control (NDO-ABSC)"
guidance:
  type: alos
  k_alpha: 0.5
  k_beta: 0.5
  k_ct: 1.0
  k_cu: 1.0
controller:
  type: backstepping
  observer: true
variants:
  frame: standard
  sgn: tanh
