<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <Fallback name="1. (navigate kitchen living_room)">
        <AtomsHold name="already done?" atoms="(robot-at living_room) (not (robot-at kitchen))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at living_room))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate kitchen living_room)" from="kitchen" to="living_room" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="2. (navigate living_room bookshelf)">
        <AtomsHold name="already done?" atoms="(robot-at bookshelf) (not (robot-at living_room))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at living_room) (not (robot-at bookshelf))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate living_room bookshelf)" from="living_room" to="bookshelf" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="3. (find blue_book bookshelf)">
        <AtomsHold name="already done?" atoms="(found blue_book)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(on blue_book bookshelf) (robot-at bookshelf)" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 45 s" msec="45000">
              <Find name="(find blue_book bookshelf)" o="blue_book" s="bookshelf" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="AtomsHold">
      <input_port name="atoms" type="std::string">PDDL literals that must all hold in the observed state</input_port>
    </Condition>
    <Action ID="Find">
      <input_port name="o" type="std::string">argument 1 of the PDDL action find</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action find</input_port>
    </Action>
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
  </TreeNodesModel>
</root>
