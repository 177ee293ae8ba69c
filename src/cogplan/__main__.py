"""`python -m cogplan …`: the command line, as the `cogplan` script runs it."""

from cogplan.cli import main

raise SystemExit(main())
