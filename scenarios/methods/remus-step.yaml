description: "Open loop on a fin vehicle: the Python Vehicle Simulator's remus100 step inputs (rpm and fins)"
label: "open-loop steps"
guidance:
  type: none
controller:
  type: open-loop
  commands:              # same schedule format as currents; rpm and degrees
    rpm: 1525.0
    delta_s_deg: [{start: 0.0, terms: [{kind: const, a: -5.0}]}, {start: 50.0, terms: []}]
    delta_r_deg: [{start: 0.0, terms: [{kind: const, a: 5.0}]}, {start: 100.0, terms: []}]
