"""Agents (obs -> control), the models they use, projection and PID control."""
