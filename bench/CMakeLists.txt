# Benchmarks: programs that print ratios measured in one run (not timed tests).
