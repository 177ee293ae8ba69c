<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <Fallback name="1. (navigate kitchen microwave)">
        <AtomsHold name="already done?" atoms="(robot-at microwave) (not (robot-at kitchen))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at microwave))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate kitchen microwave)" from="kitchen" to="microwave" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="2. (open microwave)">
        <AtomsHold name="already done?" atoms="(open microwave)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable microwave) (not (open microwave)) (robot-at microwave) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Open name="(open microwave)" c="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(open microwave)" />
              <AtomsHold name="done after all?" atoms="(open microwave)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="3. (switch-on microwave)">
        <AtomsHold name="already done?" atoms="(switched-on microwave)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(switchable microwave) (not (switched-on microwave)) (robot-at microwave)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <SwitchOn name="(switch-on microwave)" a="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(switch-on microwave)" />
              <AtomsHold name="done after all?" atoms="(switched-on microwave)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="4. (navigate microwave counter)">
        <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at microwave))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at microwave) (not (robot-at counter))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate microwave counter)" from="microwave" to="counter" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="5. (pick tomato counter)">
        <AtomsHold name="already done?" atoms="(holding tomato) (not (on tomato counter)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(on tomato counter) (robot-at counter) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Pick name="(pick tomato counter)" o="tomato" s="counter" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(pick tomato counter)" />
              <AtomsHold name="done after all?" atoms="(holding tomato) (not (on tomato counter)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="6. (navigate counter microwave)">
        <AtomsHold name="already done?" atoms="(robot-at microwave) (not (robot-at counter))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at microwave))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate counter microwave)" from="counter" to="microwave" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="7. (put-in tomato microwave)">
        <AtomsHold name="already done?" atoms="(in tomato microwave) (hand-empty) (not (holding tomato))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding tomato) (open microwave) (robot-at microwave)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <PutIn name="(put-in tomato microwave)" o="tomato" c="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(put-in tomato microwave)" />
              <AtomsHold name="done after all?" atoms="(in tomato microwave) (hand-empty) (not (holding tomato))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="8. (close microwave)">
        <AtomsHold name="already done?" atoms="(not (open microwave))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable microwave) (open microwave) (robot-at microwave) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Close name="(close microwave)" c="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(close microwave)" />
              <AtomsHold name="done after all?" atoms="(not (open microwave))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="9. (heat tomato microwave)">
        <AtomsHold name="already done?" atoms="(hot tomato) (not (cold tomato)) (not (switched-on microwave))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(in tomato microwave) (heats microwave) (not (open microwave)) (switched-on microwave)" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 180 s" msec="180000">
              <Heat name="(heat tomato microwave)" o="tomato" c="microwave" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="10. (open microwave)">
        <AtomsHold name="already done?" atoms="(open microwave)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable microwave) (not (open microwave)) (robot-at microwave) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Open name="(open microwave)" c="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(open microwave)" />
              <AtomsHold name="done after all?" atoms="(open microwave)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="11. (take-out tomato microwave)">
        <AtomsHold name="already done?" atoms="(holding tomato) (not (in tomato microwave)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(in tomato microwave) (open microwave) (robot-at microwave) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <TakeOut name="(take-out tomato microwave)" o="tomato" c="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(take-out tomato microwave)" />
              <AtomsHold name="done after all?" atoms="(holding tomato) (not (in tomato microwave)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="12. (navigate microwave table)">
        <AtomsHold name="already done?" atoms="(robot-at table) (not (robot-at microwave))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at microwave) (not (robot-at table))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate microwave table)" from="microwave" to="table" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="13. (place tomato table)">
        <AtomsHold name="already done?" atoms="(on tomato table) (hand-empty) (not (holding tomato))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding tomato) (robot-at table)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Place name="(place tomato table)" o="tomato" s="table" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(place tomato table)" />
              <AtomsHold name="done after all?" atoms="(on tomato table) (hand-empty) (not (holding tomato))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="14. (navigate table microwave)">
        <AtomsHold name="already done?" atoms="(robot-at microwave) (not (robot-at table))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at table) (not (robot-at microwave))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate table microwave)" from="table" to="microwave" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="15. (close microwave)">
        <AtomsHold name="already done?" atoms="(not (open microwave))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable microwave) (open microwave) (robot-at microwave) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Close name="(close microwave)" c="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(close microwave)" />
              <AtomsHold name="done after all?" atoms="(not (open microwave))" />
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
    <Action ID="Heat">
      <input_port name="o" type="std::string">argument 1 of the PDDL action heat</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action heat</input_port>
    </Action>
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
    <Action ID="Open">
      <input_port name="c" type="std::string">argument 1 of the PDDL action open</input_port>
    </Action>
    <Action ID="Pick">
      <input_port name="o" type="std::string">argument 1 of the PDDL action pick</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action pick</input_port>
    </Action>
    <Action ID="Place">
      <input_port name="o" type="std::string">argument 1 of the PDDL action place</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action place</input_port>
    </Action>
    <Action ID="PutIn">
      <input_port name="o" type="std::string">argument 1 of the PDDL action put-in</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action put-in</input_port>
    </Action>
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="SwitchOn">
      <input_port name="a" type="std::string">argument 1 of the PDDL action switch-on</input_port>
    </Action>
    <Action ID="TakeOut">
      <input_port name="o" type="std::string">argument 1 of the PDDL action take-out</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action take-out</input_port>
    </Action>
  </TreeNodesModel>
</root>
