<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <AlwaysSuccess name="goal already holds" />
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel />
</root>
