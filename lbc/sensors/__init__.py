"""Sensors: pure functions of a world snapshot and a frozen config (BEV, camera, weather); the BEV's ego-frame
affines."""
