"""Everything helicalc writes, one job a module.

- columns: every column's key, label, unit and format (from the result fields'
  own ``output(...)`` declarations, or one catalogue per result that is not a
  dataclass);
- emit: JSON and CSV of records, and the one output switch (emit);
- table: rich tables of records (rich imported only when a table is drawn);
- files: a file written whole or not at all, the signal handling that cleans up
  after it, and OutputError / PipeClosed;
- streams: the standard streams while the command line runs, messages for
  people, printable text;
- reports: a batch's verdicts as JUnit XML and a Markdown summary.

Nothing is imported here: ``helicalc.output.emit`` does not load rich.
"""
