<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <Fallback name="1. (navigate kitchen drawer)">
        <AtomsHold name="already done?" atoms="(robot-at drawer) (not (robot-at kitchen))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at drawer))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate kitchen drawer)" from="kitchen" to="drawer" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="2. (open drawer)">
        <AtomsHold name="already done?" atoms="(open drawer)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable drawer) (not (open drawer)) (robot-at drawer) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Open name="(open drawer)" c="drawer" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(open drawer)" />
              <AtomsHold name="done after all?" atoms="(open drawer)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="3. (take-out knife drawer)">
        <AtomsHold name="already done?" atoms="(holding knife) (not (in knife drawer)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(in knife drawer) (open drawer) (robot-at drawer) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <TakeOut name="(take-out knife drawer)" o="knife" c="drawer" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(take-out knife drawer)" />
              <AtomsHold name="done after all?" atoms="(holding knife) (not (in knife drawer)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="4. (navigate drawer counter)">
        <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at drawer))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at drawer) (not (robot-at counter))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate drawer counter)" from="drawer" to="counter" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="5. (slice tomato counter knife)">
        <AtomsHold name="already done?" atoms="(sliced tomato)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(on tomato counter) (sliceable tomato) (holding knife) (cuts knife) (robot-at counter)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 120 s" msec="120000">
                <Slice name="(slice tomato counter knife)" o="tomato" s="counter" k="knife" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(slice tomato counter knife)" />
              <AtomsHold name="done after all?" atoms="(sliced tomato)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="6. (navigate counter drawer)">
        <AtomsHold name="already done?" atoms="(robot-at drawer) (not (robot-at counter))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at drawer))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate counter drawer)" from="counter" to="drawer" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="7. (put-in knife drawer)">
        <AtomsHold name="already done?" atoms="(in knife drawer) (hand-empty) (not (holding knife))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding knife) (open drawer) (robot-at drawer)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <PutIn name="(put-in knife drawer)" o="knife" c="drawer" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(put-in knife drawer)" />
              <AtomsHold name="done after all?" atoms="(in knife drawer) (hand-empty) (not (holding knife))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="8. (close drawer)">
        <AtomsHold name="already done?" atoms="(not (open drawer))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable drawer) (open drawer) (robot-at drawer) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Close name="(close drawer)" c="drawer" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(close drawer)" />
              <AtomsHold name="done after all?" atoms="(not (open drawer))" />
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
    <Action ID="Close">
      <input_port name="c" type="std::string">argument 1 of the PDDL action close</input_port>
    </Action>
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
    <Action ID="Open">
      <input_port name="c" type="std::string">argument 1 of the PDDL action open</input_port>
    </Action>
    <Action ID="PutIn">
      <input_port name="o" type="std::string">argument 1 of the PDDL action put-in</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action put-in</input_port>
    </Action>
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="Slice">
      <input_port name="o" type="std::string">argument 1 of the PDDL action slice</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action slice</input_port>
      <input_port name="k" type="std::string">argument 3 of the PDDL action slice</input_port>
    </Action>
    <Action ID="TakeOut">
      <input_port name="o" type="std::string">argument 1 of the PDDL action take-out</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action take-out</input_port>
    </Action>
  </TreeNodesModel>
</root>
