description: "Method III: integral LOS (Borhaug-Caharija form) + NDO-based backstepping sliding-mode control"
guidance:
  type: ilos
  lookahead: 2.5         # Delta in vehicle lengths L
  sigma_y: 0.3
  sigma_z: 0.3
controller:
  type: backstepping
  observer: true
variants:
  frame: standard
  sgn: tanh
