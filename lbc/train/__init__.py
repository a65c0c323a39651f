"""Training stages: privileged BC, white-box distillation (and the direct baseline), DAgger."""
