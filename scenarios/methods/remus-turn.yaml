description: "Open loop on a fin vehicle: full rudder at full rpm, the turning circle (and roll in the turn)"
label: "open-loop turn"
guidance:
  type: none
controller:
  type: open-loop
  commands:
    rpm: 1525.0
    delta_r_deg: 15.0
