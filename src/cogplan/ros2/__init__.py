"""cogplan on ROS 2: the `cogplan` node that takes commands over DDS, and remote performers that carry out its actions.

Only this package imports rclpy, and only when a ROS 2 command runs: importing it loads nothing.

    environment.py  discovery range, the FastDDS profile and rclpy, set up before rclpy starts
    contract.py     the node's topic and service names, limits, and the JSON of each message
    runner.py       commands one at a time in front of a LiveSession: a bounded queue and its thread
    node.py         the `cogplan` node: the contract's topics and services over the runner
    sensors.py      the robot's pose, joints and camera on PyBullet
    protocol.py     the remote-performer protocol: names, timing, QoS, messages
    performers.py   the node's side of it: `PerformerLink` and `RemoteBackend`
    perform.py      the performer node (`cogplan perform`): actions carried out in a world of its own
    interfaces.py   the typed `RunCommand` action, when `cogplan_interfaces` is built
    build.py        building `cogplan_interfaces` into this Python environment
    client.py       a plain rclpy client of the node's String contract (the benchmark's and the tests')
"""
