"""The driving benchmark: suites (CoRL2017, NoCrash) and their routes, the episode runner, its records, the report."""
