"""`cogplan serve`: one long-lived process holding the language model, planner and backends, with
sessions other programs drive over HTTP and people watch live in the browser."""
