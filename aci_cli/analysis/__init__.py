"""Analysis: metrics, statistics and plots of runs."""
