"""Benchmarks, one module per benchmark (`cogplan bench …`): each stage (`stages`), parsing (`parsing`),
planning against the bare engines (`engines`), faults injected (`faults`), a server under load
(`serve`), the ROS 2 node against it (`ros2`), a one-shot command's start-up (`startup`), and the rooms faults are
benchmarked in (`rooms`, ALFRED tasks' among them); measured side by side in one run and reported with
the machine (`machine`). A front end like the CLI: it may import any part of cogplan but the CLI."""
