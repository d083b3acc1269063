"""The paper's Table 2 campaign, and Monte Carlo runs, in the simulated lab."""
