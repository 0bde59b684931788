# Benchmarks: programs that print figures; built by CI, never timed tests.
