"""Benchmarks: driving suites (CoRL2017, NoCrash) and speed measurements."""
