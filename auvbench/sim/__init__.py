"""The simulation engine: the closed loop of one stage, the fixed-step RK4 engine (scalar), user laws in
the loop, and the lanes engine with its own vectorisable math (vecmath, soa).
"""
