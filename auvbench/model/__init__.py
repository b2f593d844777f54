"""The model: the vehicle, paths, ocean environment, sensors, the guidance laws, the controllers, the
actuators and the plants, each equation in one function; the paper's published values; the user-law contract.
"""
