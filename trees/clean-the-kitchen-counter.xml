<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <Fallback name="1. (navigate kitchen sink)">
        <AtomsHold name="already done?" atoms="(robot-at sink) (not (robot-at kitchen))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at sink))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate kitchen sink)" from="kitchen" to="sink" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="2. (take-out sponge sink)">
        <AtomsHold name="already done?" atoms="(holding sponge) (not (in sponge sink)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(in sponge sink) (open sink) (robot-at sink) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <TakeOut name="(take-out sponge sink)" o="sponge" c="sink" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(take-out sponge sink)" />
              <AtomsHold name="done after all?" atoms="(holding sponge) (not (in sponge sink)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="3. (navigate sink counter)">
        <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at sink))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at sink) (not (robot-at counter))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate sink counter)" from="sink" to="counter" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="4. (clean counter sponge)">
        <AtomsHold name="already done?" atoms="(clean counter)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding sponge) (wipes sponge) (robot-at counter)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 120 s" msec="120000">
                <Clean name="(clean counter sponge)" s="counter" t="sponge" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(clean counter sponge)" />
              <AtomsHold name="done after all?" atoms="(clean counter)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="5. (navigate counter sink)">
        <AtomsHold name="already done?" atoms="(robot-at sink) (not (robot-at counter))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at sink))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate counter sink)" from="counter" to="sink" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="6. (put-in sponge sink)">
        <AtomsHold name="already done?" atoms="(in sponge sink) (hand-empty) (not (holding sponge))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding sponge) (open sink) (robot-at sink)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <PutIn name="(put-in sponge sink)" o="sponge" c="sink" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(put-in sponge sink)" />
              <AtomsHold name="done after all?" atoms="(in sponge sink) (hand-empty) (not (holding sponge))" />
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
    <Action ID="Clean">
      <input_port name="s" type="std::string">argument 1 of the PDDL action clean</input_port>
      <input_port name="t" type="std::string">argument 2 of the PDDL action clean</input_port>
    </Action>
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
    <Action ID="PutIn">
      <input_port name="o" type="std::string">argument 1 of the PDDL action put-in</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action put-in</input_port>
    </Action>
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="TakeOut">
      <input_port name="o" type="std::string">argument 1 of the PDDL action take-out</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action take-out</input_port>
    </Action>
  </TreeNodesModel>
</root>
