"""`cogplan serve`: one long-lived process holding the language model, planner and backends, with
sessions other programs drive over HTTP and people watch live in the browser.

A thin adapter over the session (`cogplan.session.LiveSession`): it may import the session and what
lies below it, never the CLI; only this package imports FastAPI and uvicorn."""
