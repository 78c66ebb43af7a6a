"""Figure and report generator for hevdp result folders (solve, study, sweep).

Modules:
  results     reading and validating result folders
  engine_map  engine fuel map, BSFC and the optimal operating line
  style       colours and labels shared by all figures
  figures     the five figures (cycle, engine map, soc, gears, trade-off)
  report      report.md / report.html
  output      all-or-nothing output folders
"""


class InputError(Exception):
    """Bad input: the message names the file (and field or column)."""
