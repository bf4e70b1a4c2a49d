"""tooluse report: figures and statistics over the runs of a sweep.

Called by `tooluse report DIR`; reads the tidy CSV tables of every run
folder under DIR (see docs/run-outputs.md) with pandas and writes report.md
with its figures (matplotlib) and tables (scipy's Mann-Whitney U tests).
"""
