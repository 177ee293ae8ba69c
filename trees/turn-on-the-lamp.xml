<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <Fallback name="1. (navigate kitchen lamp)">
        <AtomsHold name="already done?" atoms="(robot-at lamp) (not (robot-at kitchen))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at lamp))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate kitchen lamp)" from="kitchen" to="lamp" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="2. (switch-on lamp)">
        <AtomsHold name="already done?" atoms="(switched-on lamp)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(switchable lamp) (not (switched-on lamp)) (robot-at lamp)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <SwitchOn name="(switch-on lamp)" a="lamp" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(switch-on lamp)" />
              <AtomsHold name="done after all?" atoms="(switched-on lamp)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="AtomsHold">
      <input_port name="atoms" type="std::string">PDDL literals that must all hold in the observed state</input_port>
    </Condition>
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="SwitchOn">
      <input_port name="a" type="std::string">argument 1 of the PDDL action switch-on</input_port>
    </Action>
  </TreeNodesModel>
</root>
