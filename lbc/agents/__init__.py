"""Agents (obs -> control), the models they use, their checkpoints (model files) and inputs, projection and PID
control."""
