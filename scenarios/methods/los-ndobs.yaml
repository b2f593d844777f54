description: "Method II: conventional LOS (constant look-ahead) + NDO-based backstepping sliding-mode control"
guidance:
  type: los
  lookahead: 2.5         # Delta in vehicle lengths L
controller:
  type: backstepping
  observer: true
variants:
  frame: standard
  sgn: tanh
