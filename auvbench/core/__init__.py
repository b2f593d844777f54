"""The ground: errors, limits, checked file reading and writing, the JSON reader, angles, the error metrics,
the compile switch (jit), and the state and signal layout every layer shares. Imports nothing of auvbench
but itself.
"""
