"""SUMO-backed world: towns, traffic, signals, ego dynamics, routes, autopilot, events."""
