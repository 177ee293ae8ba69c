"""Benchmarks, one module per benchmark (`cogplan bench …`): each stage (`stages`), parsing (`parsing`),
planning against the bare engines (`engines`), faults injected (`faults`) and a server under load
(`serve`); measured side by side in one run and reported with the machine (`machine`)."""
